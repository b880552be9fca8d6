#pragma once
// Height fields for the tests and benchmarks: `samples` x `samples` grey levels over a square
// `size` metres across from `origin`, the level at sample (i, j) (i along x, j along z) given
// by grey(i, j), in [0, 1].
#include <cstddef>
#include <memory>
#include <vector>

#include "core/colliders/height_field.hpp"

namespace plume::test {

template <class Grey>
HeightField square_height_field(const Vec3f& origin, float size, float height, std::size_t samples, Grey&& grey) {
  HeightField field;
  field.origin = origin;
  field.size_x = field.size_z = size;
  field.height = height;
  field.columns = field.rows = samples;
  std::vector<float> levels(samples * samples);
  for (std::size_t j = 0; j < samples; ++j) {
    for (std::size_t i = 0; i < samples; ++i) levels[j * samples + i] = grey(i, j);
  }
  field.grey = std::make_shared<const std::vector<float>>(std::move(levels));
  return field;
}

}  // namespace plume::test
