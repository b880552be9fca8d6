#pragma once
// A solid capsule: the points within r of the segment ab.
//   distance: |p - closest(p)| - r, closest(p) = a + h (b - a), h = clamp((p - a).(b - a) / |b - a|^2, 0, 1);
//   entry: the earliest of the segment's entries into the side of the cylinder (its axial
//          coordinate within [0, |b - a|]) and into the end spheres at a and b.
#include "core/colliders/aabb.hpp"
#include "core/colliders/surface_distance.hpp"

namespace plume {

struct SolidCapsule {
  Vec3f a{0.0f, 0.0f, 0.0f};
  Vec3f b{0.0f, 1.0f, 0.0f};
  float radius = 0.5f;  // > 0
};

[[nodiscard]] SurfaceDistance surface_distance(const SolidCapsule& capsule, const Vec3f& p) noexcept;
[[nodiscard]] float segment_entry(const SolidCapsule& capsule, const Vec3f& p0, const Vec3f& s) noexcept;
[[nodiscard]] Aabb bounds(const SolidCapsule& capsule) noexcept;

}  // namespace plume
