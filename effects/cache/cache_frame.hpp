#pragma once
// CacheFrame: one effect's live particles at one moment, as the cache files store them:
// every layer's particles in spawn order (by id), layer after layer, in flat columns. The
// World's views hold particles in pool order, which compaction shuffles; sorting by id
// makes two caches of the same state equal byte for byte, and row k of a layer the same
// particle as row k of a `plume simulate --dump` of the same step.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <plume/particle_view.hpp>

namespace plume {

struct CacheFrame {
  std::string effect;               // the effect's name
  std::vector<std::string> layers;  // layer names, in the order their rows come
  std::vector<std::size_t> layer_start;  // row where each layer begins; one more entry: the end
  double time = 0.0;                // s of scene time
  std::uint64_t step = 0;
  // Of the run: the steps between cached frames, and the fingerprint of its scene, step,
  // integrator and seed (scene_fingerprint.hpp), which a reader checks the cache against.
  std::uint64_t steps_apart = 1;
  std::uint64_t fingerprint = 0;
  // One value per row. Colour, alpha and size are 1 and age 0 where a layer has no such
  // column (as Plume draws it).
  std::vector<float> x, y, z, vx, vy, vz, red, green, blue, alpha, size, age;
  std::vector<std::uint64_t> id;
  std::vector<std::uint8_t> layer;  // the row's index into `layers`
  // The row's place among its layer's live particles, as the World held them: the order a
  // renderer draws them in (additive sums and depth-sort ties), which springs index.
  std::vector<std::uint32_t> pool_index;

  [[nodiscard]] std::size_t rows() const noexcept { return id.size(); }

  // Empties the frame for `effect` at `time` / `step`, keeping the columns' memory.
  void reset(std::string_view effect_name, double t, std::uint64_t step_number);
  // Appends a layer's particles, in id order. Throws std::length_error past 255 layers.
  void append(const ParticleView& view);
};

}  // namespace plume
