#pragma once
// Explicit and symplectic Euler for particles that nothing couples, with the derivative's
// gather phase fused into the solver's update.
//
// The generic solvers (core/integrators/) call derivative(), whose gather writes the six
// columns of dx/dt = (v, f/m), and then read them back to update the state. Here the
// update reads v and f/m where the gather would have produced them, so those six columns
// are never written: phases 1 and 2 (clear, accumulate) run as in derivative(), and phase 3
// (gather) becomes part of the update loop. Every float operation is the generic one, in
// the same order, so the result is bit-identical to explicit_euler_step and
// symplectic_euler_step on the same ParticleOde:
//   Euler (ColumnAlgebra::combine, in place):   x' = x + (0 + h v),   v' = v + (0 + h (f/m))
//   symplectic Euler (ColumnAlgebra::add_part): v' = v + h (f/m),     x' = x + h v'
#include <cstddef>

#include "systems/particle_ode.hpp"

namespace plume {
namespace detail {

// One loop over the particles, all three axes at once; restrict lets it vectorise.
template <bool kSymplectic>
void fused_euler_update(std::size_t n, float h, float* __restrict x, float* __restrict y, float* __restrict z,
                        float* __restrict vx, float* __restrict vy, float* __restrict vz,
                        const float* __restrict fx, const float* __restrict fy, const float* __restrict fz,
                        const float* __restrict inverse_mass) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    // Phase 3, gathered into registers: dv/dt = f/m (a pinned particle has 1/m = 0).
    const float ax = fx[i] * inverse_mass[i], ay = fy[i] * inverse_mass[i], az = fz[i] * inverse_mass[i];
    const float ux = vx[i], uy = vy[i], uz = vz[i];
    if constexpr (kSymplectic) {
      // Kick, then drift with the new velocity.
      const float wx = ux + h * ax, wy = uy + h * ay, wz = uz + h * az;
      vx[i] = wx;
      vy[i] = wy;
      vz[i] = wz;
      x[i] = x[i] + h * wx;
      y[i] = y[i] + h * wy;
      z[i] = z[i] + h * wz;
    } else {
      // y = x + sum_j a_j k_j with one term: the sum starts from 0, as combine's does.
      x[i] = x[i] + (0.0f + h * ux);
      y[i] = y[i] + (0.0f + h * uy);
      z[i] = z[i] + (0.0f + h * uz);
      vx[i] = ux + (0.0f + h * ax);
      vy[i] = uy + (0.0f + h * ay);
      vz[i] = uz + (0.0f + h * az);
    }
  }
}

}  // namespace detail

// Advances the particles of `ode` by h in place: symplectic Euler when `symplectic`,
// explicit Euler otherwise. Springs too: every force is accumulated before the update.
template <class Executor>
void fused_particle_euler_step(ParticleOde<Executor>& ode, bool symplectic, double h) {
  const double t = ode.time();
  ode.accumulate_forces();
  const ParticleSpan& p = ode.particles();
  const float hf = static_cast<float>(h);
  Executor::blocks(p.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    const auto update = symplectic ? detail::fused_euler_update<true> : detail::fused_euler_update<false>;
    update(e - b, hf, p.x + b, p.y + b, p.z + b, p.vx + b, p.vy + b, p.vz + b, ode.force(0) + b,
           ode.force(1) + b, ode.force(2) + b, ode.inverse_mass() + b);
  });
  ode.set_time(t + h);
}

}  // namespace plume
