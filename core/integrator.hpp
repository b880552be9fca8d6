#pragma once
// The integrators Plume offers by name, and one call that steps any system with any of them.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/integrators/bdf2.hpp"
#include "core/integrators/explicit_euler.hpp"
#include "core/integrators/implicit_euler.hpp"
#include "core/integrators/midpoint.hpp"
#include "core/integrators/runge_kutta4.hpp"
#include "core/integrators/symplectic_euler.hpp"
#include "core/integrators/velocity_verlet.hpp"

namespace plume {

enum class Integrator { euler, midpoint, rk4, symplectic_euler, verlet, implicit_euler, bdf2 };

// The integrators that step every system, particle pools included.
inline constexpr std::array<Integrator, 5> kIntegrators = {
    Integrator::euler, Integrator::midpoint, Integrator::rk4, Integrator::symplectic_euler,
    Integrator::verlet};
// Every integrator Plume names: those above, implicit Euler and BDF2, which step() takes for
// a system whose state is an Eigen vector of doubles (EigenStateSystem), such as the
// reference problems; ParticleSystem::step takes them for particle pools.
inline constexpr std::array<Integrator, 7> kAllIntegrators = {
    Integrator::euler, Integrator::midpoint, Integrator::rk4, Integrator::symplectic_euler,
    Integrator::verlet, Integrator::implicit_euler, Integrator::bdf2};

constexpr std::string_view name(Integrator m) {
  switch (m) {
    case Integrator::euler: return "euler";
    case Integrator::midpoint: return "midpoint";
    case Integrator::rk4: return "rk4";
    case Integrator::symplectic_euler: return "symplectic_euler";
    case Integrator::verlet: return "verlet";
    case Integrator::implicit_euler: return "implicit_euler";
    case Integrator::bdf2: return "bdf2";
  }
  return "?";
}

inline std::optional<Integrator> parse_integrator(std::string_view text) {
  for (Integrator m : kAllIntegrators) {
    if (name(m) == text) return m;
  }
  return std::nullopt;
}

// "euler, midpoint, rk4, ...": every integrator by name, for messages that list a scene's
// valid choices (a ParticleSystem takes all of them).
inline std::string integrator_names() {
  std::string out;
  for (Integrator m : kAllIntegrators) {
    if (!out.empty()) out += ", ";
    out += name(m);
  }
  return out;
}

constexpr bool needs_second_order(Integrator m) {
  return m == Integrator::symplectic_euler || m == Integrator::verlet;
}

// Advances `sys` by h with the method M, chosen at compile time. The symplectic methods need
// a second-order system and implicit Euler and BDF2 an Eigen-vector state; asked of any other, they
// throw std::invalid_argument.
template <Integrator M, OdeSystem S>
void step(S& sys, double h, SolverWorkspace<typename S::State>& w) {
  if constexpr (M == Integrator::euler) {
    explicit_euler_step(sys, h, w);
  } else if constexpr (M == Integrator::midpoint) {
    midpoint_step(sys, h, w);
  } else if constexpr (M == Integrator::rk4) {
    runge_kutta4_step(sys, h, w);
  } else if constexpr (M == Integrator::symplectic_euler || M == Integrator::verlet) {
    if constexpr (!SecondOrderSystem<S>) {
      throw std::invalid_argument(std::string(name(M)) + " needs a second-order system (positions and velocities)");
    } else if constexpr (M == Integrator::verlet) {
      velocity_verlet_step(sys, h, w);
    } else {
      symplectic_euler_step(sys, h, w);
    }
  } else {
    static_assert(M == Integrator::implicit_euler || M == Integrator::bdf2);
    if constexpr (!EigenStateSystem<S>) {
      throw std::invalid_argument(
          std::string(name(M)) +
          " needs a system whose state is an Eigen vector of doubles (the reference problems "
          "of plume accuracy); a ParticleSystem steps its pool with its own linearised implicit method");
    } else if constexpr (M == Integrator::bdf2) {
      bdf2_step(sys, h, w);
    } else {
      implicit_euler_step(sys, h, w);
    }
  }
}

// Calls fn(std::integral_constant<Integrator, m>{}): the method as a compile-time constant,
// so that a loop inside fn steps with step<M> and does not choose the method again each step.
template <class Fn>
void with_integrator(Integrator m, Fn&& fn) {
  using enum Integrator;
  switch (m) {
    case euler: return fn(std::integral_constant<Integrator, euler>{});
    case midpoint: return fn(std::integral_constant<Integrator, midpoint>{});
    case rk4: return fn(std::integral_constant<Integrator, rk4>{});
    case symplectic_euler: return fn(std::integral_constant<Integrator, symplectic_euler>{});
    case verlet: return fn(std::integral_constant<Integrator, verlet>{});
    case implicit_euler: return fn(std::integral_constant<Integrator, implicit_euler>{});
    case bdf2: return fn(std::integral_constant<Integrator, bdf2>{});
  }
}

// Advances `sys` by h with method m, as step<M>.
template <OdeSystem S>
void step(Integrator m, S& sys, double h, SolverWorkspace<typename S::State>& w) {
  with_integrator(m, [&](auto method) { step<decltype(method)::value>(sys, h, w); });
}

}  // namespace plume
