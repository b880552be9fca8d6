#pragma once
#include <cmath>
#include <numbers>

#include "core/particle_block.hpp"
#include "core/vec3.hpp"

namespace plume {

// Uniform wind: drag towards the air's velocity, f = c (w(t) - v). The air speed may pulse,
// w(t) = w (1 + A sin(2 pi f t)), a time-dependent field.
struct Wind {
  Vec3f velocity{1.0f, 0.0f, 0.0f};
  float coefficient = 0.5f;
  float gust_amplitude = 0.0f;
  float gust_frequency = 0.0f;  // Hz

  [[nodiscard]] Vec3f air_velocity(double t) const {
    const double pulse = 1.0 + gust_amplitude * std::sin(2.0 * std::numbers::pi * gust_frequency * t);
    return velocity * static_cast<float>(pulse);
  }

  void accumulate(ParticleBlock b, double t) const {
    const Vec3f w = air_velocity(t);
    const float c = coefficient, wx = w.x(), wy = w.y(), wz = w.z();  // locals: stores could alias members
    for (std::size_t i = 0; i < b.n; ++i) {
      b.fx[i] += c * (wx - b.vx[i]);
      b.fy[i] += c * (wy - b.vy[i]);
      b.fz[i] += c * (wz - b.vz[i]);
    }
  }
};

}  // namespace plume
