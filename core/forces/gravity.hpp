#pragma once
#include "core/particle_block.hpp"
#include "core/vec3.hpp"

namespace plume {

// Uniform gravity: f = m g.
struct Gravity {
  Vec3f g{0.0f, -9.81f, 0.0f};

  void accumulate(ParticleBlock& b, double /*t*/) const {
    for (std::size_t i = 0; i < b.n; ++i) {
      b.fx[i] += b.mass[i] * g.x();
      b.fy[i] += b.mass[i] * g.y();
      b.fz[i] += b.mass[i] * g.z();
    }
  }
};

}  // namespace plume
