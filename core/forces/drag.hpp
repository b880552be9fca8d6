#pragma once
#include "core/particle_block.hpp"

namespace plume {

// Viscous drag, the lecture's f = -k_d v: it bleeds kinetic energy and stabilises a system.
struct Drag {
  float k = 0.1f;

  void accumulate(ParticleBlock b, double /*t*/) const {
    const float c = k;  // a local: the stores below could alias a member, not a local
    for (std::size_t i = 0; i < b.n; ++i) {
      b.fx[i] -= c * b.vx[i];
      b.fy[i] -= c * b.vy[i];
      b.fz[i] -= c * b.vz[i];
    }
  }
};

}  // namespace plume
