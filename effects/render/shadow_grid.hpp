#pragma once
// Self-shadowing smoke: each lit particle's transmittance towards one directional light,
// from a coarse density grid in light space, built on the CPU every frame.
//
// Light space: c along the light's travel (w = -towards, c = p . w grows away from the
// light), a and b across it. A sprite of diameter d and opacity alpha blocks a share
// alpha pi d^2 / 4 / A of the light through an area A it sits in, so a column of them
// has the optical depth of their summed blocking areas over its cross-section:
//   tau = k sum_i alpha_i pi d_i^2 / 4 / (da db),   T = exp(-tau)
// (Beer-Lambert: for a slab of n particles per m^3 of cross-section s = alpha pi d^2 / 4,
// thickness L, tau = k s n L; k, the light's shadow_opacity, is 1 for sprites that block
// what they cover). Each particle puts its blocking area into the cell holding its centre;
// a column's exclusive prefix sum along c gives each cell the area in front of it, and a
// particle sees that plus half its own cell's other particles (a cell's particles lie,
// on average, half in front of one another), so a lone particle is unshadowed (T = 1).
//
// Cells: `resolution` along c over the particles' extent; across, the same unless that
// makes cells narrower than the largest sprite's radius (a sprite shadows a column about
// its width, not a thin line behind its centre).
//
// In parallel (core/parallel.hpp) and deterministic: the particles are cut into chunks
// fixed by their count alone; each chunk sums into its own grid in particle order, the
// grids are summed cell by cell in chunk order, so the sums, and every transmittance, are
// the same at any thread count. Scratch grows to the largest frame seen and is reused.
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace plume {

// One layer's lit particles, columns of `count`; size and alpha null where the layer has
// none (default_size, alpha 1). Its transmittances go to `transmittance[0, count)`.
struct ShadowCasters {
  std::size_t count = 0;
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
  const float* size = nullptr;
  const float* alpha = nullptr;
  float default_size = 0.1f;
  float* transmittance = nullptr;
};

class ShadowGrid {
 public:
  explicit ShadowGrid(int resolution = 32) : resolution_(resolution) {}

  // `towards`: the direction towards the light (any length > 0); `opacity`: k above.
  void transmittance(std::span<const ShadowCasters> layers, const Vec3f& towards, float opacity);

 private:
  // The particles' light-space box and largest radius.
  struct Bounds {
    Vec3f low{Vec3f::Constant(std::numeric_limits<float>::max())};
    Vec3f high{Vec3f::Constant(std::numeric_limits<float>::lowest())};
    float radius = 0.0f;
  };
  void to_light_space(std::span<const ShadowCasters> layers, const Vec3f& towards);
  void splat(std::size_t cells_a, std::size_t cells_b, std::size_t cells_c);
  void prefix(std::size_t columns, std::size_t cells_c);

  int resolution_;
  // Per particle, all layers one after another: light-space position, blocking area, radius, cell.
  std::vector<float> a_, b_, c_, area_, radius_;
  std::vector<std::size_t> cell_;
  std::vector<Bounds> bounds_;      // per chunk
  std::vector<float> chunk_grids_;  // per chunk, a grid of blocking area
  std::vector<float> in_front_;     // per cell: area in front of it (exclusive prefix)
  std::vector<float> own_;          // per cell: area in it
  std::size_t chunks_ = 0;
  std::size_t chunk_size_ = 0;
};

}  // namespace plume
