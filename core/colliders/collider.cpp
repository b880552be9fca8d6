#include "core/colliders/collider.hpp"

#include <Eigen/Geometry>

namespace plume {
namespace {

constexpr int kBisections = 24;

// A segment that starts inside a convex shape leaves it once: bisect for where, keeping the
// end still inside.
float segment_exit(const ColliderShape& shape, const Vec3f& p0, const Vec3f& s) noexcept {
  const auto outside = [&](float t) {
    return std::visit([&](const auto& sh) { return surface_distance(sh, p0 + t * s).distance > 0.0f; }, shape);
  };
  if (outside(0.0f)) return 0.0f;
  if (!outside(1.0f)) return kNoHit;
  float in = 0.0f, out = 1.0f;
  for (int b = 0; b < kBisections; ++b) {
    const float middle = 0.5f * (in + out);
    (outside(middle) ? out : in) = middle;
  }
  return in;
}

}  // namespace

SurfaceDistance surface_distance(const Collider& c, const Vec3f& p) noexcept {
  SurfaceDistance d = std::visit([&](const auto& shape) { return surface_distance(shape, p); }, c.shape);
  if (c.inside) {
    d.distance = -d.distance;
    d.normal = -d.normal;
  }
  return d;
}

float segment_entry(const Collider& c, const Vec3f& p0, const Vec3f& s) noexcept {
  if (c.inside) {
    // A level set need not be convex: it is marched from inside as from outside.
    if (const auto* level_set = std::get_if<LevelSet>(&c.shape)) return segment_exit(*level_set, p0, s);
    return segment_exit(c.shape, p0, s);
  }
  return std::visit([&](const auto& shape) { return segment_entry(shape, p0, s); }, c.shape);
}

Aabb bounds(const Collider& c) noexcept {
  if (c.inside) return Aabb::everywhere();
  return std::visit([](const auto& shape) { return bounds(shape); }, c.shape);
}

Vec3f centre(const ColliderShape& shape) noexcept {
  struct Centre {
    Vec3f operator()(const SolidSphere& s) const { return s.centre; }
    Vec3f operator()(const SolidBox& b) const { return b.centre; }
    Vec3f operator()(const SolidCapsule& c) const { return 0.5f * (c.a + c.b); }
    Vec3f operator()(const HeightField& f) const {
      return f.origin + Vec3f(0.5f * f.size_x, 0.0f, 0.5f * f.size_z);
    }
    Vec3f operator()(const LevelSet& s) const { return s.centre; }
  };
  return std::visit(Centre{}, shape);
}

void move_shape(ColliderShape& shape, const Vec3f& to, const Eigen::Matrix3f& turn) noexcept {
  struct Move {
    const Vec3f& to;
    const Eigen::Matrix3f& turn;
    void operator()(SolidSphere& s) const { s.centre = to; }
    void operator()(SolidBox& b) const {
      b.centre = to;
      b.rotation = turn * b.rotation;
    }
    void operator()(SolidCapsule& c) const {
      const Vec3f half = turn * (0.5f * (c.b - c.a));
      c.a = to - half;
      c.b = to + half;
    }
    void operator()(HeightField& f) const { f.origin = to - Vec3f(0.5f * f.size_x, 0.0f, 0.5f * f.size_z); }
    void operator()(LevelSet& s) const {
      s.centre = to;
      s.rotation = turn * s.rotation;
    }
  };
  std::visit(Move{to, turn}, shape);
}

Eigen::Matrix3f turn_over(const Vec3f& angular_velocity, float h) noexcept {
  const float angle = angular_velocity.norm() * h;
  if (!(angle > 0.0f)) return Eigen::Matrix3f::Identity();
  return Eigen::AngleAxisf(angle, angular_velocity.normalized()).toRotationMatrix();
}

void move_kinematically(Collider& c, float h) noexcept {
  if (c.moves()) move_shape(c.shape, centre(c.shape) + c.velocity * h, turn_over(c.angular_velocity, h));
}

}  // namespace plume
