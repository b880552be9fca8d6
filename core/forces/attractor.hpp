#pragma once
#include <cmath>

#include "core/particle_block.hpp"
#include "core/vec3.hpp"

namespace plume {

// A point attractor (a repeller for negative strength) with Plummer softening:
// a = s (c - x) / (|c - x|^2 + eps^2)^(3/2), inverse-square far away and finite at the
// centre, so particles passing through it are not flung out. f = m a.
struct Attractor {
  Vec3f centre{0.0f, 0.0f, 0.0f};
  float strength = 1.0f;
  float softening = 0.1f;

  void accumulate(ParticleBlock b, double /*t*/) const {
    // Locals: the stores below could alias members, never locals.
    const float eps2 = softening * softening, s = strength;
    const float cx = centre.x(), cy = centre.y(), cz = centre.z();
    for (std::size_t i = 0; i < b.n; ++i) {
      const float dx = cx - b.x[i], dy = cy - b.y[i], dz = cz - b.z[i];
      const float r2 = dx * dx + dy * dy + dz * dz + eps2;
      const float scale = b.mass[i] * s / (r2 * std::sqrt(r2));
      b.fx[i] += scale * dx;
      b.fy[i] += scale * dy;
      b.fz[i] += scale * dz;
    }
  }
};

}  // namespace plume
