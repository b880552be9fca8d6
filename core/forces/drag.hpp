#pragma once
#include "core/particle_block.hpp"

namespace plume {

// Viscous drag, the lecture's f = -k_d v: it bleeds kinetic energy and stabilises a system.
struct Drag {
  float k = 0.1f;

  void accumulate(ParticleBlock& b, double /*t*/) const {
    for (std::size_t i = 0; i < b.n; ++i) {
      b.fx[i] -= k * b.vx[i];
      b.fy[i] -= k * b.vy[i];
      b.fz[i] -= k * b.vz[i];
    }
  }
};

}  // namespace plume
