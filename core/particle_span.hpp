#pragma once
// A run of particles' positions and velocities, column by column: a view into a pool or a
// scratch state, never owning.
#include <cstddef>

namespace plume {

struct ParticleSpan {
  std::size_t n = 0;
  float* x = nullptr;
  float* y = nullptr;
  float* z = nullptr;
  float* vx = nullptr;
  float* vy = nullptr;
  float* vz = nullptr;

  // Column c in the order x, y, z, vx, vy, vz.
  [[nodiscard]] float* column(std::size_t c) const noexcept {
    float* const columns[6] = {x, y, z, vx, vy, vz};
    return columns[c];
  }
  [[nodiscard]] ParticleSpan subspan(std::size_t offset, std::size_t count) const noexcept {
    return {count, x + offset, y + offset, z + offset, vx + offset, vy + offset, vz + offset};
  }
};

}  // namespace plume
