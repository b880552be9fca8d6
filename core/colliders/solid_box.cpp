#include "core/colliders/solid_box.hpp"

#include <algorithm>
#include <cmath>

namespace plume {
namespace {

float sign_of(float v) noexcept { return v < 0.0f ? -1.0f : 1.0f; }

}  // namespace

SurfaceDistance surface_distance(const SolidBox& box, const Vec3f& p) noexcept {
  const Vec3f q = box.rotation.transpose() * (p - box.centre);
  const Vec3f a = q.cwiseAbs() - box.half_extents;
  const Vec3f signs(sign_of(q.x()), sign_of(q.y()), sign_of(q.z()));
  if ((a.array() > 0.0f).any()) {
    const Vec3f outside = a.cwiseMax(0.0f);
    const float length = outside.norm();
    return {length, box.rotation * Vec3f(signs.cwiseProduct(outside) / length)};
  }
  // Inside: the nearest face is the one the point is least deep behind.
  Eigen::Index axis = 0;
  const float depth = a.maxCoeff(&axis);
  Vec3f normal = Vec3f::Zero();
  normal[axis] = signs[axis];
  return {depth, box.rotation * normal};
}

float segment_entry(const SolidBox& box, const Vec3f& p0, const Vec3f& s) noexcept {
  const Vec3f q = box.rotation.transpose() * (p0 - box.centre);
  const Vec3f d = box.rotation.transpose() * s;
  float enter = 0.0f, leave = 1.0f;
  for (int k = 0; k < 3; ++k) {
    const float e = box.half_extents[k];
    if (d[k] == 0.0f) {
      // Parallel to the slab: inside it for the whole step or never.
      if (std::abs(q[k]) > e) return kNoHit;
      continue;
    }
    const float t1 = (-e - q[k]) / d[k], t2 = (e - q[k]) / d[k];
    enter = std::max(enter, std::min(t1, t2));
    leave = std::min(leave, std::max(t1, t2));
    if (enter > leave) return kNoHit;
  }
  return enter;
}

Aabb bounds(const SolidBox& box) noexcept {
  // The rotated box's extent along world axis i is sum_k |R_ik| e_k.
  const Vec3f reach = box.rotation.cwiseAbs() * box.half_extents;
  return {box.centre - reach, box.centre + reach};
}

}  // namespace plume
