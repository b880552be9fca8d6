#include "core/colliders/solid_sphere.hpp"

#include <cmath>

namespace plume {

SurfaceDistance surface_distance(const SolidSphere& sphere, const Vec3f& p) noexcept {
  const Vec3f r = p - sphere.centre;
  const float length = r.norm();
  // At the centre every direction is the way out: take up.
  const Vec3f normal = length > 0.0f ? Vec3f(r / length) : Vec3f(0.0f, 1.0f, 0.0f);
  return {length - sphere.radius, normal};
}

float segment_entry(const SolidSphere& sphere, const Vec3f& p0, const Vec3f& s) noexcept {
  // |m + t s|^2 = r^2 with m = p0 - c: a t^2 + 2 b t + c = 0.
  const Vec3f m = p0 - sphere.centre;
  const float c = m.squaredNorm() - sphere.radius * sphere.radius;
  if (c <= 0.0f) return 0.0f;  // starts inside
  const float a = s.squaredNorm();
  const float b = m.dot(s);
  if (b >= 0.0f || a == 0.0f) return kNoHit;  // moving away, or not moving
  const float discriminant = b * b - a * c;
  if (discriminant < 0.0f) return kNoHit;
  const float t = (-b - std::sqrt(discriminant)) / a;
  return t <= 1.0f ? t : kNoHit;
}

Aabb bounds(const SolidSphere& sphere) noexcept {
  return {sphere.centre.array() - sphere.radius, sphere.centre.array() + sphere.radius};
}

}  // namespace plume
