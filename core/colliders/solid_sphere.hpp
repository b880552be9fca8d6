#pragma once
// A solid sphere |p - c| <= r.
//   distance: |p - c| - r, normal (p - c) / |p - c|;
//   entry: the smaller root of |p0 - c + t s|^2 = r^2.
#include "core/colliders/aabb.hpp"
#include "core/colliders/surface_distance.hpp"

namespace plume {

struct SolidSphere {
  Vec3f centre{0.0f, 0.0f, 0.0f};
  float radius = 1.0f;  // > 0
};

[[nodiscard]] SurfaceDistance surface_distance(const SolidSphere& sphere, const Vec3f& p) noexcept;
[[nodiscard]] float segment_entry(const SolidSphere& sphere, const Vec3f& p0, const Vec3f& s) noexcept;
[[nodiscard]] Aabb bounds(const SolidSphere& sphere) noexcept;

}  // namespace plume
