#include "effects/render/shadow_grid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/parallel.hpp"

namespace plume {
namespace {

// Particles per chunk at least, and chunks at most: a chunk's grid (32^3 floats, 128 KiB)
// costs its zeroing and its share of the cell sums, worth it only over thousands of
// particles; eight chunks keep two to eight cores busy on the splat.
constexpr std::size_t kChunkGrain = 4096;
constexpr std::size_t kMaxChunks = 8;
// Cells per task in the cell loops, particles per task in the particle loops.
constexpr std::size_t kCellGrain = 4096;

// Extents below this (a lone particle, a flat sheet) still give cells a positive size.
constexpr float kSmallestExtent = 1e-3f;

}  // namespace

void ShadowGrid::to_light_space(std::span<const ShadowCasters> layers, const Vec3f& towards) {
  const Vec3f w = -towards.normalized();
  const Vec3f helper = std::abs(w.x()) < 0.9f ? Vec3f::UnitX() : Vec3f::UnitY();
  const Vec3f u = w.cross(helper).normalized();
  const Vec3f v = w.cross(u);
  std::size_t first = 0;
  for (const ShadowCasters& layer : layers) {
    float* a = a_.data() + first;
    float* b = b_.data() + first;
    float* c = c_.data() + first;
    float* area = area_.data() + first;
    float* radius = radius_.data() + first;
    parallel_blocks(layer.count, kStreamGrain, [=](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i != end; ++i) {
        const Vec3f p(layer.x[i], layer.y[i], layer.z[i]);
        a[i] = p.dot(u);
        b[i] = p.dot(v);
        c[i] = p.dot(w);
        const float d = layer.size != nullptr ? layer.size[i] : layer.default_size;
        const float opacity = layer.alpha != nullptr ? std::clamp(layer.alpha[i], 0.0f, 1.0f) : 1.0f;
        area[i] = opacity * std::numbers::pi_v<float> * 0.25f * d * d;
        radius[i] = 0.5f * d;
      }
    });
    first += layer.count;
  }
}

void ShadowGrid::splat(std::size_t cells_a, std::size_t cells_b, std::size_t cells_c) {
  const std::size_t cells = cells_a * cells_b * cells_c;
  const std::size_t n = cell_.size();
  const std::size_t size = chunk_size_;
  float* grids = chunk_grids_.data();
  const std::size_t* cell = cell_.data();
  const float* area = area_.data();
  parallel_blocks(chunks_, 1, [=](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k != end; ++k) {
      float* grid = grids + k * cells;
      std::fill_n(grid, cells, 0.0f);
      for (std::size_t i = k * size, last = std::min(n, (k + 1) * size); i < last; ++i) grid[cell[i]] += area[i];
    }
  });
  float* own = own_.data();
  const std::size_t chunks = chunks_;
  parallel_blocks(cells, kCellGrain, [=](std::size_t begin, std::size_t end) {
    for (std::size_t q = begin; q != end; ++q) {
      float sum = 0.0f;
      for (std::size_t k = 0; k < chunks; ++k) sum += grids[k * cells + q];  // chunk order
      own[q] = sum;
    }
  });
}

void ShadowGrid::prefix(std::size_t columns, std::size_t cells_c) {
  const float* own = own_.data();
  float* in_front = in_front_.data();
  parallel_blocks(columns, kCellGrain / cells_c + 1, [=](std::size_t begin, std::size_t end) {
    for (std::size_t column = begin; column != end; ++column) {
      float sum = 0.0f;
      for (std::size_t q = column * cells_c, last = q + cells_c; q < last; ++q) {
        in_front[q] = sum;
        sum += own[q];
      }
    }
  });
}

void ShadowGrid::transmittance(std::span<const ShadowCasters> layers, const Vec3f& towards, float opacity) {
  std::size_t n = 0;
  for (const ShadowCasters& layer : layers) n += layer.count;
  if (n == 0) return;
  for (std::vector<float>* column : {&a_, &b_, &c_, &area_, &radius_}) column->resize(n);
  cell_.resize(n);
  to_light_space(layers, towards);

  // Chunks fixed by the particle count alone.
  chunk_size_ = std::max(kChunkGrain, (n + kMaxChunks - 1) / kMaxChunks);
  chunks_ = (n + chunk_size_ - 1) / chunk_size_;
  bounds_.resize(chunks_);
  std::vector<Bounds>& bounds = bounds_;
  {
    const float *a = a_.data(), *b = b_.data(), *c = c_.data(), *radius = radius_.data();
    Bounds* out = bounds.data();
    const std::size_t size = chunk_size_;
    parallel_blocks(chunks_, 1, [=](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k != end; ++k) {
        Bounds box;
        for (std::size_t i = k * size, last = std::min(n, (k + 1) * size); i < last; ++i) {
          const Vec3f p(a[i], b[i], c[i]);
          box.low = box.low.cwiseMin(p);
          box.high = box.high.cwiseMax(p);
          box.radius = std::max(box.radius, radius[i]);
        }
        out[k] = box;
      }
    });
  }
  Bounds box;
  for (const Bounds& chunk : bounds) {
    box.low = box.low.cwiseMin(chunk.low);
    box.high = box.high.cwiseMax(chunk.high);
    box.radius = std::max(box.radius, chunk.radius);
  }

  // Cells: `resolution_` along the light; across, no narrower than the largest radius.
  const auto resolution = static_cast<std::size_t>(resolution_);
  const Vec3f extent = (box.high - box.low).cwiseMax(Vec3f::Constant(kSmallestExtent));
  const float across = static_cast<float>(resolution);
  const float da = std::max(extent.x() / across, box.radius);
  const float db = std::max(extent.y() / across, box.radius);
  const float dc = extent.z() / across;
  const auto cells_on = [&](float length, float cell) {
    return std::clamp<std::size_t>(static_cast<std::size_t>(length / cell) + 1, 1, resolution);
  };
  const std::size_t cells_a = cells_on(extent.x(), da), cells_b = cells_on(extent.y(), db), cells_c = resolution;
  const std::size_t cells = cells_a * cells_b * cells_c;
  chunk_grids_.resize(std::max(chunk_grids_.size(), chunks_ * cells));
  own_.resize(std::max(own_.size(), cells));
  in_front_.resize(std::max(in_front_.size(), cells));

  {
    const float *a = a_.data(), *b = b_.data(), *c = c_.data();
    std::size_t* cell = cell_.data();
    const Vec3f low = box.low;
    const auto index = [](float offset, float width, std::size_t count) {
      return std::min(count - 1, static_cast<std::size_t>(std::max(offset / width, 0.0f)));
    };
    parallel_blocks(n, kStreamGrain, [=](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i != end; ++i) {
        const std::size_t ia = index(a[i] - low.x(), da, cells_a);
        const std::size_t ib = index(b[i] - low.y(), db, cells_b);
        const std::size_t ic = index(c[i] - low.z(), dc, cells_c);
        cell[i] = (ia * cells_b + ib) * cells_c + ic;
      }
    });
  }
  splat(cells_a, cells_b, cells_c);
  prefix(cells_a * cells_b, cells_c);

  // tau = k (area in front + half the rest of the own cell) / cross-section.
  const float scale = opacity / (da * db);
  std::size_t first = 0;
  for (const ShadowCasters& layer : layers) {
    const std::size_t* cell = cell_.data() + first;
    const float* area = area_.data() + first;
    const float* in_front = in_front_.data();
    const float* own = own_.data();
    float* out = layer.transmittance;
    parallel_blocks(layer.count, kStreamGrain, [=](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i != end; ++i) {
        const std::size_t q = cell[i];
        const float blocking = in_front[q] + 0.5f * std::max(own[q] - area[i], 0.0f);
        out[i] = std::exp(-scale * blocking);
      }
    });
    first += layer.count;
  }
}

}  // namespace plume
