#pragma once
#include "core/particle_block.hpp"
#include "core/vec3.hpp"

namespace plume {

// Uniform gravity: f = m g.
struct Gravity {
  Vec3f g{0.0f, -9.81f, 0.0f};

  void accumulate(ParticleBlock b, double /*t*/) const {
    const float gx = g.x(), gy = g.y(), gz = g.z();  // locals: stores could alias members
    for (std::size_t i = 0; i < b.n; ++i) {
      b.fx[i] += b.mass[i] * gx;
      b.fy[i] += b.mass[i] * gy;
      b.fz[i] += b.mass[i] * gz;
    }
  }
};

}  // namespace plume
