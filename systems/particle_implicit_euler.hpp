#pragma once
// Linearised implicit Euler for particles that nothing couples: Baraff and Witkin's step
//   (M - h df/dv - h^2 df/dx) dv = h (f0 + h df/dx v0)
// with no springs. The fields' velocity-linear part gives df/dv = -c I (velocity_damping.hpp)
// and the rest is taken explicitly (df/dx = 0), so each particle's system is diagonal:
//   dv = h f0 / (m + h c) = h a0 / (1 + h c / m),   v1 = v0 + dv,   x1 = x0 + h v1.
// Gravity and drag alone make it the exact backward Euler step: on v' = -(c/m) v it
// multiplies v by 1 / (1 + h c / m), a decay at every h. A pinned particle (1/m = 0) has
// a0 = 0 and keeps its velocity.
#include <cstddef>

#include "core/column_state.hpp"
#include "core/parallel.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// `ode` is a ParticleOde over particles whose inverse masses are `inverse_mass`; the
// Executor runs the loop (serially in a chunk, in parallel over a pool).
template <class Executor, class Ode>
void particle_implicit_euler_step(Ode& ode, const float* inverse_mass, double damping, double h,
                                  SolverWorkspace<ColumnState<float>>& w) {
  ColumnState<float>& x = w.state(0, ode);
  ColumnState<float>& rate = w.state(1, ode);
  ode.get_state(x);
  ode.derivative(rate);
  const std::size_t n = x.size();
  const float hf = static_cast<float>(h), hc = static_cast<float>(h * damping);
  Executor::blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t c = 0; c < 3; ++c) {
      float* position = x.column(c);
      float* velocity = x.column(3 + c);
      const float* a = rate.column(3 + c);
      for (std::size_t i = b; i < e; ++i) {
        velocity[i] += hf * a[i] / (1.0f + hc * inverse_mass[i]);
        position[i] += hf * velocity[i];
      }
    }
  });
  ode.set_state(x);
  ode.set_time(ode.time() + h);
}

}  // namespace plume
