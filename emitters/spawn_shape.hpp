#pragma once
// Where in space an emitter puts new particles, relative to its origin. Every shape is
// sampled uniformly over its volume (or area, for the disc) from three unit random numbers:
//   point   the origin itself;
//   sphere  a ball of radius R:       r = R cbrt(u1), direction uniform on the sphere;
//   box     a box of half extents h:  (2u - 1) h per axis;
//   disc    a disc of radius R facing n:  r = R sqrt(u1), angle 2 pi u2;
//   cone    a solid cone, apex at the origin, opening along axis a with half-angle alpha and
//           height H: depth H cbrt(u1), radius depth tan(alpha) sqrt(u2), angle 2 pi u3.
// The cube and square roots undo the growth of volume (r^3) and area (r^2) with radius.
#include <variant>

#include "core/vec3.hpp"

namespace plume {

struct PointShape {};

struct SphereShape {
  float radius = 1.0f;
};

struct BoxShape {
  Vec3f half_extents{0.5f, 0.5f, 0.5f};
};

struct DiscShape {
  float radius = 1.0f;
  Vec3f normal{0.0f, 1.0f, 0.0f};  // unit length
};

struct ConeShape {
  float height = 1.0f;
  float angle_degrees = 30.0f;   // half-angle, in [0, 90)
  Vec3f axis{0.0f, 1.0f, 0.0f};  // unit length
};

using SpawnShape = std::variant<PointShape, SphereShape, BoxShape, DiscShape, ConeShape>;

// The offset from the emitter's origin for unit random numbers u1, u2, u3 in [0, 1).
[[nodiscard]] Vec3f sample_shape(const SpawnShape& shape, float u1, float u2, float u3) noexcept;

}  // namespace plume
