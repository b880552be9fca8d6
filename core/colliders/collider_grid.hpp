#pragma once
// The broad phase: a uniform grid over the colliders' bounds, so that a particle tests only
// the colliders whose bounds share a cell with its step's. Built by a counting sort (count
// per cell, prefix sum, place in collider order), so each cell lists its colliders in index
// order. Unbounded colliders (containers) are in no cell: every particle tests them.
//
// Cells are about the size of a typical (median) collider, so a small collider sits in a few
// cells and a particle's step, short beside it, in one. Colliders and steps beyond the grid
// fall into its border cells. A query that spans several cells meets a collider once: only
// in the cell holding the low corner of the query's and the collider's overlap.
//
// tighten() gives each entry its collider's part in that cell, what remains of its bounds
// there (a terrain's part reaches only as high as the terrain under that cell). A query
// within one cell, most steps, and the screen then test the parts; a query across cells
// tests the whole bounds.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/colliders/aabb.hpp"

namespace plume {

class ColliderGrid {
 public:
  // Rebuilds over `bounds` (collider i's at i). Keeps its buffers: a rebuild over the same
  // colliders allocates only where they came to fill more cells than ever before.
  void build(std::span<const Aabb> bounds);

  // Sets each entry's part to part(collider, its bounds cut to the cell's box), which must
  // hold all of that box where the collider can be met (an empty box, lo above hi, where
  // there is none), until the next build.
  template <class Part>
  void tighten(Part&& part) {
    cut_parts();
    for (std::size_t k = 0; k < entries_.size(); ++k) parts_[k] = part(entries_[k], parts_[k]);
    unite_parts();
    tight_ = true;
  }

  // Calls visit(i) for each collider i whose bounds overlap `query` (for a query within one
  // cell, once tightened: whose part there does), unbounded ones first.
  template <class Visit>
  void visit(const Aabb& query, Visit&& visit) const {
    for (const std::uint32_t i : unbounded_) visit(i);
    if (cell_start_.empty() || !query.overlaps(domain_)) return;
    const Cell lo = cell_of(query.lo), hi = cell_of(query.hi);
    const bool one_cell = lo.x == hi.x && lo.y == hi.y && lo.z == hi.z;
    for (int z = lo.z; z <= hi.z; ++z) {
      for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
          const std::size_t cell = index({x, y, z});
          for (std::uint32_t k = cell_start_[cell]; k != cell_start_[cell + 1]; ++k) {
            const std::uint32_t i = entries_[k];
            if (one_cell) {
              // Within the cell's box the bounds and their part there are the same test.
              if (query.overlaps(tight_ ? parts_[k] : bounds_[i])) visit(i);
              continue;
            }
            if (!query.overlaps(bounds_[i])) continue;
            if (index(cell_of(query.lo.cwiseMax(bounds_[i].lo))) != cell) continue;
            visit(i);
          }
        }
      }
    }
  }

  // For `count` steps, step g from (x0, y0, z0)[g] to (x, y, z)[g]: clears maybe[g] where no
  // bounded collider's bounds can overlap the step's box, that is where the step stays in one
  // cell and misses the union of that cell's parts; leaves it elsewhere. A loop without
  // branches, for the compiler to vectorise (gathers of the cells' unions).
  void screen(const float* x0, const float* y0, const float* z0, const float* x, const float* y, const float* z,
              std::size_t count, std::uint32_t* maybe) const noexcept;

  // Where the bounded colliders are (meaningless while there are none: then cells() is 0).
  [[nodiscard]] const Aabb& domain() const noexcept { return domain_; }
  [[nodiscard]] bool has_unbounded() const noexcept { return !unbounded_.empty(); }
  [[nodiscard]] std::size_t cells() const noexcept { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

 private:
  struct Cell {
    int x, y, z;
  };
  // A point's cell along one axis, without branches, so that screen's loop vectorises: a NaN
  // falls in cell 0 (std::max(0, NaN) is 0), points beyond the grid, infinities too, in its
  // border cells.
  [[nodiscard]] static int axis_cell(float p, float lo, float inverse, float last) noexcept {
    return static_cast<int>(std::min(last, std::max(0.0f, (p - lo) * inverse)));
  }
  [[nodiscard]] Cell cell_of(const Vec3f& p) const noexcept {
    const auto axis = [&](int k) {
      return axis_cell(p[k], domain_.lo[k], inverse_cell_[k], static_cast<float>(counts_[k] - 1));
    };
    return {axis(0), axis(1), axis(2)};
  }
  // Each entry's bounds cut to its cell's box.
  void cut_parts();
  // Empties every cell's union; unite grows cell's by part; unite_parts makes every cell's
  // anew from its parts.
  void clear_unions();
  void unite(std::size_t cell, const Aabb& part) noexcept;
  void unite_parts();
  [[nodiscard]] std::size_t index(const Cell& c) const noexcept {
    return (static_cast<std::size_t>(c.z) * static_cast<std::size_t>(counts_[1]) + static_cast<std::size_t>(c.y)) *
               static_cast<std::size_t>(counts_[0]) +
           static_cast<std::size_t>(c.x);
  }

  Aabb domain_;
  Vec3f inverse_cell_{1.0f, 1.0f, 1.0f};
  int counts_[3] = {1, 1, 1};
  std::vector<Aabb> bounds_;
  std::vector<std::uint32_t> unbounded_;
  std::vector<std::uint32_t> cell_start_;  // cells + 1 offsets into entries_
  std::vector<std::uint32_t> entries_;
  std::vector<Aabb> parts_;  // beside entries_ once tightened: the entry's collider's part in its cell
  bool tight_ = false;
  // Per cell, the union of its parts (empty: lo above hi), axis by axis.
  std::vector<float> union_lo_[3], union_hi_[3];
  std::vector<float> extents_;          // build scratch: the colliders' sizes, for the median
  std::vector<std::uint32_t> cursor_;   // build scratch: where each cell's next entry goes
};

}  // namespace plume
