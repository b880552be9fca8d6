#pragma once
// The integrators Plume offers by name, and one call that steps any system with any of them.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/integrators/explicit_euler.hpp"
#include "core/integrators/midpoint.hpp"
#include "core/integrators/runge_kutta4.hpp"
#include "core/integrators/symplectic_euler.hpp"
#include "core/integrators/velocity_verlet.hpp"

namespace plume {

enum class Integrator { euler, midpoint, rk4, symplectic_euler, verlet };

inline constexpr std::array<Integrator, 5> kIntegrators = {
    Integrator::euler, Integrator::midpoint, Integrator::rk4, Integrator::symplectic_euler,
    Integrator::verlet};

constexpr std::string_view name(Integrator m) {
  switch (m) {
    case Integrator::euler: return "euler";
    case Integrator::midpoint: return "midpoint";
    case Integrator::rk4: return "rk4";
    case Integrator::symplectic_euler: return "symplectic_euler";
    case Integrator::verlet: return "verlet";
  }
  return "?";
}

inline std::optional<Integrator> parse_integrator(std::string_view text) {
  for (Integrator m : kIntegrators) {
    if (name(m) == text) return m;
  }
  return std::nullopt;
}

// "euler, midpoint, rk4, ...": for error messages that list the valid choices.
inline std::string integrator_names() {
  std::string out;
  for (Integrator m : kIntegrators) {
    if (!out.empty()) out += ", ";
    out += name(m);
  }
  return out;
}

constexpr bool needs_second_order(Integrator m) {
  return m == Integrator::symplectic_euler || m == Integrator::verlet;
}

// Advances `sys` by h with method m. The symplectic methods need a second-order system.
template <OdeSystem S>
void step(Integrator m, S& sys, double h, SolverWorkspace<typename S::State>& w) {
  switch (m) {
    case Integrator::euler: return explicit_euler_step(sys, h, w);
    case Integrator::midpoint: return midpoint_step(sys, h, w);
    case Integrator::rk4: return runge_kutta4_step(sys, h, w);
    case Integrator::symplectic_euler:
    case Integrator::verlet:
      if constexpr (SecondOrderSystem<S>) {
        if (m == Integrator::verlet) return velocity_verlet_step(sys, h, w);
        return symplectic_euler_step(sys, h, w);
      } else {
        throw std::invalid_argument(std::string(name(m)) +
                                    " needs a second-order system (positions and velocities)");
      }
  }
}

}  // namespace plume
