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

  void accumulate(ParticleBlock& b, double t) const {
    const Vec3f w = air_velocity(t);
    for (std::size_t i = 0; i < b.n; ++i) {
      b.fx[i] += coefficient * (w.x() - b.vx[i]);
      b.fy[i] += coefficient * (w.y() - b.vy[i]);
      b.fz[i] += coefficient * (w.z() - b.vz[i]);
    }
  }
};

}  // namespace plume
