#include "core/colliders/collider_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace plume {
namespace {

// Enough cells that a thousand colliders each get their own, few enough that the offsets
// stay a few hundred KiB.
constexpr double kMostCells = 1 << 16;

}  // namespace

void ColliderGrid::build(std::span<const Aabb> bounds) {
  bounds_.assign(bounds.begin(), bounds.end());
  tight_ = false;
  unbounded_.clear();
  extents_.clear();
  bool any = false;
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    if (bounds_[i].unbounded()) {
      unbounded_.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    domain_ = any ? domain_.merged(bounds_[i]) : bounds_[i];
    any = true;
    extents_.push_back((bounds_[i].hi - bounds_[i].lo).maxCoeff());
  }
  cell_start_.clear();
  entries_.clear();
  if (!any) {
    // An empty domain: no step reaches it.
    domain_ = {Aabb::everywhere().hi, Aabb::everywhere().lo};
    return;
  }

  // Cell edge: the median collider's size, grown until the grid has at most kMostCells.
  std::nth_element(extents_.begin(), extents_.begin() + static_cast<std::ptrdiff_t>(extents_.size() / 2), extents_.end());
  const Vec3f span = domain_.hi - domain_.lo;
  double edge = std::max<double>(extents_[extents_.size() / 2], span.maxCoeff() / 256.0);
  if (!(edge > 0.0)) edge = 1.0;
  const auto count = [&](int k) { return std::max(1, static_cast<int>(std::ceil(span[k] / edge))); };
  while (static_cast<double>(count(0)) * count(1) * count(2) > kMostCells) edge *= 1.25;
  for (int k = 0; k < 3; ++k) {
    counts_[k] = count(k);
    inverse_cell_[k] = static_cast<float>(1.0 / edge);
  }

  // Counting sort: colliders per cell, offsets, then each collider into its cells in order.
  const std::size_t cells = static_cast<std::size_t>(counts_[0]) * counts_[1] * counts_[2];
  cell_start_.assign(cells + 1, 0);
  const auto for_each_cell = [&](const Aabb& box, auto&& fn) {
    const Cell lo = cell_of(box.lo), hi = cell_of(box.hi);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) fn(index({x, y, z}));
  };
  for (const Aabb& box : bounds_) {
    if (!box.unbounded()) for_each_cell(box, [&](std::size_t c) { ++cell_start_[c + 1]; });
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  entries_.resize(cell_start_[cells]);
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  clear_unions();
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    if (bounds_[i].unbounded()) continue;
    for_each_cell(bounds_[i], [&](std::size_t c) {
      entries_[cursor_[c]++] = static_cast<std::uint32_t>(i);
      unite(c, bounds_[i]);
    });
  }
}

void ColliderGrid::clear_unions() {
  for (int k = 0; k < 3; ++k) {
    union_lo_[k].assign(cells(), std::numeric_limits<float>::infinity());
    union_hi_[k].assign(cells(), -std::numeric_limits<float>::infinity());
  }
}

void ColliderGrid::unite(std::size_t cell, const Aabb& part) noexcept {
  for (int k = 0; k < 3; ++k) {
    union_lo_[k][cell] = std::min(union_lo_[k][cell], part.lo[k]);
    union_hi_[k][cell] = std::max(union_hi_[k][cell], part.hi[k]);
  }
}

void ColliderGrid::cut_parts() {
  // Each cell's box, grown past rounding so that it holds every point cell_of puts in the
  // cell; a border cell's reaches without end outwards, as cell_of's border cells do.
  const float big = std::numeric_limits<float>::infinity();
  Vec3f edge, margin;
  for (int k = 0; k < 3; ++k) {
    edge[k] = 1.0f / inverse_cell_[k];
    margin[k] = 1e-3f * edge[k] + 8.0f * std::numeric_limits<float>::epsilon() *
                                      std::max(std::abs(domain_.lo[k]), std::abs(domain_.hi[k]));
  }
  parts_.resize(entries_.size());
  for (int z = 0; z < counts_[2]; ++z) {
    for (int y = 0; y < counts_[1]; ++y) {
      for (int x = 0; x < counts_[0]; ++x) {
        const int cell[3] = {x, y, z};
        Aabb box;
        for (int k = 0; k < 3; ++k) {
          const auto at = [&](int edge_number) { return domain_.lo[k] + edge[k] * static_cast<float>(edge_number); };
          box.lo[k] = cell[k] == 0 ? -big : at(cell[k]) - margin[k];
          box.hi[k] = cell[k] == counts_[k] - 1 ? big : at(cell[k] + 1) + margin[k];
        }
        const std::size_t c = index({x, y, z});
        for (std::uint32_t e = cell_start_[c]; e != cell_start_[c + 1]; ++e) {
          const Aabb& whole = bounds_[entries_[e]];
          parts_[e] = {whole.lo.cwiseMax(box.lo), whole.hi.cwiseMin(box.hi)};
        }
      }
    }
  }
}

void ColliderGrid::unite_parts() {
  clear_unions();
  for (std::size_t c = 0; c < cells(); ++c) {
    for (std::uint32_t e = cell_start_[c]; e != cell_start_[c + 1]; ++e) unite(c, parts_[e]);
  }
}

void ColliderGrid::screen(const float* x0, const float* y0, const float* z0, const float* x, const float* y,
                          const float* z, std::size_t count, std::uint32_t* maybe) const noexcept {
  if (cell_start_.empty()) return;
  // cell_of and index with the grid's members in locals: read through `this` beside the
  // stores to `maybe`, they would keep the loop from vectorising.
  const float lx = domain_.lo.x(), ly = domain_.lo.y(), lz = domain_.lo.z();
  const float ix = inverse_cell_.x(), iy = inverse_cell_.y(), iz = inverse_cell_.z();
  const float mx = static_cast<float>(counts_[0] - 1), my = static_cast<float>(counts_[1] - 1),
              mz = static_cast<float>(counts_[2] - 1);
  const int nx = counts_[0], ny = counts_[1];
  const float *ulx = union_lo_[0].data(), *uly = union_lo_[1].data(), *ulz = union_lo_[2].data();
  const float *uhx = union_hi_[0].data(), *uhy = union_hi_[1].data(), *uhz = union_hi_[2].data();
  const auto cell = [&](float px, float py, float pz) {
    return (axis_cell(pz, lz, iz, mz) * ny + axis_cell(py, ly, iy, my)) * nx + axis_cell(px, lx, ix, mx);
  };
  const auto u = [](bool b) { return static_cast<std::uint32_t>(b); };
  for (std::size_t g = 0; g < count; ++g) {
    const int from = cell(x0[g], y0[g], z0[g]), to = cell(x[g], y[g], z[g]);
    const std::uint32_t overlaps =
        u(ulx[to] <= std::max(x[g], x0[g])) & u(std::min(x[g], x0[g]) <= uhx[to]) &
        u(uly[to] <= std::max(y[g], y0[g])) & u(std::min(y[g], y0[g]) <= uhy[to]) &
        u(ulz[to] <= std::max(z[g], z0[g])) & u(std::min(z[g], z0[g]) <= uhz[to]);
    maybe[g] &= u(from != to) | overlaps;
  }
}

}  // namespace plume
