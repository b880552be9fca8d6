#pragma once
// Terrain: heights on a regular grid over the rectangle [origin.x, origin.x + size_x] x
// [origin.z, origin.z + size_z], y(x, z) = origin.y + height * g(x, z), where g in [0, 1] is
// the grid's grey level interpolated bilinearly between samples. The solid is below it.
//   distance: (y - y(x, z)) n_y, the height above the surface to first order along the
//             normal n = (-dy/dx, 1, -dy/dz) / |.|, the gradient of the bilinear patch;
//   entry: the cells under the step are walked in order; over a cell the bilinear height
//          along a straight step is quadratic in t, so where the step first goes under the
//          surface is a root, found in closed form (no sampling that could step over a ridge).
// Outside its rectangle a height field has no surface.
#include <cstddef>
#include <memory>
#include <vector>

#include "core/colliders/aabb.hpp"
#include "core/colliders/surface_distance.hpp"

namespace plume {

struct HeightField {
  Vec3f origin{0.0f, 0.0f, 0.0f};
  float size_x = 1.0f, size_z = 1.0f;  // > 0
  float height = 1.0f;                 // metres at grey 1
  std::size_t columns = 2, rows = 2;   // samples along x and z, each >= 2
  // rows x columns grey levels in [0, 1], row by row from origin.z; shared by the copies
  // every effect's model makes.
  std::shared_ptr<const std::vector<float>> grey;
};

[[nodiscard]] SurfaceDistance surface_distance(const HeightField& field, const Vec3f& p) noexcept;
[[nodiscard]] float segment_entry(const HeightField& field, const Vec3f& p0, const Vec3f& s) noexcept;
[[nodiscard]] Aabb bounds(const HeightField& field) noexcept;
// The part of `region` (within the field's bounds) where a point can lie under the surface,
// or within `reach` of it, or a step's worth below it as bounds() has it: as high as the
// highest sample over the region (and the reach the steepest slope there gives a distance),
// as low as a metre under the lowest.
[[nodiscard]] Aabb bounds_within(const HeightField& field, float reach, const Aabb& region) noexcept;

}  // namespace plume
