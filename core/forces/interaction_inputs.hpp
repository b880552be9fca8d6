#pragma once
// What an interaction force reads of a pool: every live particle's state, by index, since a
// particle's neighbours can be anywhere in it.
#include <cstddef>
#include <cstdint>

namespace plume {

struct InteractionInputs {
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
  const float* vx = nullptr;
  const float* vy = nullptr;
  const float* vz = nullptr;
  const float* inverse_mass = nullptr;  // 0 pins a particle: interactions move it no more than fields do
  const std::uint64_t* serial = nullptr;  // who is who, whatever order the pool is in
};

// An acceleration, m/s^2.
struct Acceleration {
  float x = 0.0f, y = 0.0f, z = 0.0f;
};

}  // namespace plume
