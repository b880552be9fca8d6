#pragma once
// A solid box: centre c, half extents e, rotated by R. In the box's frame q = R^T (p - c):
//   distance: with a = |q| - e, |max(a, 0)| outside and max(a_x, a_y, a_z) inside; the
//             normal the gradient, R times that of the nearest face, edge or corner;
//   entry: the slab test, t where the segment has entered all three slabs |q_k| <= e_k.
#include <Eigen/Core>

#include "core/colliders/aabb.hpp"
#include "core/colliders/surface_distance.hpp"

namespace plume {

struct SolidBox {
  Vec3f centre{0.0f, 0.0f, 0.0f};
  Vec3f half_extents{0.5f, 0.5f, 0.5f};  // each >= 0
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // box frame to world
};

[[nodiscard]] SurfaceDistance surface_distance(const SolidBox& box, const Vec3f& p) noexcept;
[[nodiscard]] float segment_entry(const SolidBox& box, const Vec3f& p0, const Vec3f& s) noexcept;
[[nodiscard]] Aabb bounds(const SolidBox& box) noexcept;

}  // namespace plume
