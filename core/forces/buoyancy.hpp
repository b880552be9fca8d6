#pragma once
#include "core/particle_block.hpp"
#include "core/vec3.hpp"

namespace plume {

// Buoyancy of hot gas that cools as it ages: an upward acceleration b while the particle
// is hot, falling off as it cools towards the air's temperature,
//   f = m b up / (1 + age / t_c),
// Newtonian cooling linearised into a rational fall-off (cheap, vectorises, never negative):
// after t_c seconds the lift is half, after 3 t_c a quarter. Pools without ages (no life
// columns) get the full lift, f = m b up. b is net of gravity only if the effect has no
// gravity of its own.
struct Buoyancy {
  Vec3f up{0.0f, 1.0f, 0.0f};  // unit length
  float lift = 1.0f;           // b, m/s^2
  float cooling_time = 1.0f;   // t_c, s, > 0

  void accumulate(ParticleBlock b, double /*t*/) const {
    // Locals: the stores below could alias members, never locals.
    const float ux = up.x() * lift, uy = up.y() * lift, uz = up.z() * lift;
    const float inv_tc = 1.0f / cooling_time;
    if (b.age == nullptr) {
      for (std::size_t i = 0; i < b.n; ++i) {
        b.fx[i] += b.mass[i] * ux;
        b.fy[i] += b.mass[i] * uy;
        b.fz[i] += b.mass[i] * uz;
      }
      return;
    }
    for (std::size_t i = 0; i < b.n; ++i) {
      const float scale = b.mass[i] / (1.0f + b.age[i] * inv_tc);
      b.fx[i] += scale * ux;
      b.fy[i] += scale * uy;
      b.fz[i] += scale * uz;
    }
  }
};

}  // namespace plume
