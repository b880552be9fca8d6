#include "core/colliders/solid_capsule.hpp"

#include <algorithm>
#include <cmath>

#include "core/colliders/solid_sphere.hpp"

namespace plume {

SurfaceDistance surface_distance(const SolidCapsule& capsule, const Vec3f& p) noexcept {
  const Vec3f axis = capsule.b - capsule.a;
  const float length_squared = axis.squaredNorm();
  const float h = length_squared > 0.0f ? std::clamp((p - capsule.a).dot(axis) / length_squared, 0.0f, 1.0f) : 0.0f;
  return surface_distance(SolidSphere{capsule.a + h * axis, capsule.radius}, p);
}

float segment_entry(const SolidCapsule& capsule, const Vec3f& p0, const Vec3f& s) noexcept {
  if (surface_distance(capsule, p0).distance <= 0.0f) return 0.0f;
  float first = std::min(segment_entry(SolidSphere{capsule.a, capsule.radius}, p0, s),
                         segment_entry(SolidSphere{capsule.b, capsule.radius}, p0, s));
  const Vec3f axis = capsule.b - capsule.a;
  const float length = axis.norm();
  if (length == 0.0f) return first;
  const Vec3f u = axis / length;
  // Across the axis: |m_perp + t s_perp|^2 = r^2.
  const Vec3f m = p0 - capsule.a;
  const Vec3f m_perp = m - m.dot(u) * u, s_perp = s - s.dot(u) * u;
  const float a = s_perp.squaredNorm(), b = m_perp.dot(s_perp);
  const float c = m_perp.squaredNorm() - capsule.radius * capsule.radius;
  const float discriminant = b * b - a * c;
  if (a > 0.0f && b < 0.0f && discriminant >= 0.0f) {
    const float t = (-b - std::sqrt(discriminant)) / a;
    const float along = (m + t * s).dot(u);
    if (t >= 0.0f && t <= 1.0f && along >= 0.0f && along <= length) first = std::min(first, t);
  }
  return first;
}

Aabb bounds(const SolidCapsule& capsule) noexcept {
  return Aabb::around(capsule.a, capsule.b).grown(capsule.radius);
}

}  // namespace plume
