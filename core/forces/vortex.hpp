#pragma once
#include "core/particle_block.hpp"
#include "core/vec3.hpp"

namespace plume {

// A vortex line through `centre` along the unit `axis`. With r the offset from the line,
// the acceleration is tangential, a = s (axis x r) / (|r|^2 + r_c^2): it grows linearly
// inside the core radius r_c (solid-body swirl) and falls off as 1/|r| outside (a free
// vortex), so it is finite everywhere. f = m a.
struct Vortex {
  Vec3f centre{0.0f, 0.0f, 0.0f};
  Vec3f axis{0.0f, 1.0f, 0.0f};
  float strength = 1.0f;
  float core_radius = 0.5f;

  void accumulate(ParticleBlock b, double /*t*/) const {
    // Locals: the stores below could alias members, never locals.
    const float ax = axis.x(), ay = axis.y(), az = axis.z();
    const float cx = centre.x(), cy = centre.y(), cz = centre.z();
    const float rc2 = core_radius * core_radius, s = strength;
    for (std::size_t i = 0; i < b.n; ++i) {
      float rx = b.x[i] - cx, ry = b.y[i] - cy, rz = b.z[i] - cz;
      const float along = rx * ax + ry * ay + rz * az;
      rx -= along * ax;
      ry -= along * ay;
      rz -= along * az;
      const float scale = b.mass[i] * s / (rx * rx + ry * ry + rz * rz + rc2);
      b.fx[i] += scale * (ay * rz - az * ry);
      b.fy[i] += scale * (az * rx - ax * rz);
      b.fz[i] += scale * (ax * ry - ay * rx);
    }
  }
};

}  // namespace plume
