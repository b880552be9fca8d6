#pragma once
// Classic fourth-order Runge-Kutta for particles that nothing couples, with the derivative's
// gather phase fused into the stages' updates (as particle_euler.hpp does for Euler).
//
// The generic runge_kutta4_step keeps the step's start x0 and four derivatives k1..k4, each
// six columns that derivative()'s gather writes, (v, f/m), and the combinations read back.
// Here each stage reads v and f/m where the gather would have written them, adds the stage's
// share to a running sum S of the final combination, and writes the next trial state, so
// only x0 and S are kept: with c = (h/2, h/2, h) the trial coefficients and w = (h/6, h/3,
// h/3, h/6) the weights,
//   stage 1:  S = 0 + w1 k1,   state = x0 + (0 + c1 k1)
//   stage 2:  S = S + w2 k2,   state = x0 + (0 + c2 k2)
//   stage 3:  S = S + w3 k3,   state = x0 + (0 + c3 k3)
//   stage 4:  state = x0 + (S + w4 k4)
// which are the generic combinations' float operations in their order (ColumnAlgebra::combine
// sums its terms from 0, first to last, and adds x last), so the result is bit-identical to
// runge_kutta4_step on the same ParticleOde.
#include <cstddef>

#include "core/solver_workspace.hpp"
#include "systems/particle_ode.hpp"

namespace plume {
namespace detail {

// Which of the four stages an update ends.
enum class Rk4Stage { first, middle, last };

// One stage's update of one axis over n particles: position x, velocity v (the derivative's
// point, then the next trial state), their values x0, v0 at the step's start and their sums
// sx, sv; restrict lets the loop vectorise.
template <Rk4Stage kStage>
void fused_rk4_axis(std::size_t n, float trial, float weight, float* __restrict x, float* __restrict v,
                    const float* __restrict x0, const float* __restrict v0, float* __restrict sx,
                    float* __restrict sv, const float* __restrict f, const float* __restrict inverse_mass) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    // dx/dt = v and dv/dt = f/m, where the gather would have written them.
    const float kx = v[i], kv = f[i] * inverse_mass[i];
    if constexpr (kStage == Rk4Stage::last) {
      x[i] = x0[i] + (sx[i] + weight * kx);
      v[i] = v0[i] + (sv[i] + weight * kv);
    } else {
      if constexpr (kStage == Rk4Stage::first) {
        sx[i] = 0.0f + weight * kx;
        sv[i] = 0.0f + weight * kv;
      } else {
        sx[i] = sx[i] + weight * kx;
        sv[i] = sv[i] + weight * kv;
      }
      x[i] = x0[i] + (0.0f + trial * kx);
      v[i] = v0[i] + (0.0f + trial * kv);
    }
  }
}

}  // namespace detail

// Advances the particles of `ode` by h in place with classic RK4. The workspace's states 0
// and 1 hold x0 and S.
template <class Executor>
void fused_particle_rk4_step(ParticleOde<Executor>& ode, double h, SolverWorkspace<ColumnState<float>>& w) {
  using State = ColumnState<float>;
  State& x0 = w.state(0, ode);
  State& sum = w.state(1, ode);
  const double t = ode.time();
  ode.get_state(x0);
  // The coefficients as combine rounds them: each double to float once.
  const float half = static_cast<float>(0.5 * h), whole = static_cast<float>(h);
  const float sixth = static_cast<float>(h / 6), third = static_cast<float>(h / 3);
  const ParticleSpan& p = ode.particles();
  const auto stage = [&]<detail::Rk4Stage kStage>(float trial, float weight) {
    ode.accumulate_forces();
    Executor::blocks(p.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < 3; ++c) {
        detail::fused_rk4_axis<kStage>(e - b, trial, weight, p.column(c) + b, p.column(3 + c) + b,
                                       x0.column(c) + b, x0.column(3 + c) + b, sum.column(c) + b,
                                       sum.column(3 + c) + b, ode.force(c) + b, ode.inverse_mass() + b);
      }
    });
  };
  stage.template operator()<detail::Rk4Stage::first>(half, sixth);
  ode.set_time(t + 0.5 * h);
  stage.template operator()<detail::Rk4Stage::middle>(half, third);
  stage.template operator()<detail::Rk4Stage::middle>(whole, third);
  ode.set_time(t + h);
  stage.template operator()<detail::Rk4Stage::last>(0.0f, sixth);
}

}  // namespace plume
