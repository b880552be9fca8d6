#pragma once
// A collider: a solid shape, how particles bounce off it, and how it moves.
//   restitution k_r, friction mu, epsilon: as for planes (core/plane_collider.hpp);
//   inside: the solid is everything outside the shape, which keeps particles in (a container);
//   kill: a particle that touches it dies (a drain), with no bounce;
//   velocity, angular_velocity: a kinematic collider moves by them every step, about its
//   centre, and its surface velocity v + w x (x - centre) enters the response.
// Every query here sees the shape from the particles' side: with `inside` the distance and
// normal are negated, and a segment enters the solid where it leaves the shape.
#include <Eigen/Core>
#include <string>
#include <variant>

#include "core/colliders/solid_box.hpp"
#include "core/colliders/solid_capsule.hpp"
#include "core/colliders/height_field.hpp"
#include "core/colliders/level_set.hpp"
#include "core/colliders/solid_sphere.hpp"

namespace plume {

using ColliderShape = std::variant<SolidSphere, SolidBox, SolidCapsule, HeightField, LevelSet>;

struct Collider {
  std::string name;  // how a host finds it; may be empty
  ColliderShape shape;
  float restitution = 0.5f;  // k_r in [0, 1]
  float friction = 0.0f;     // Coulomb coefficient mu >= 0
  float epsilon = 1e-3f;     // contact distance, metres
  bool inside = false;
  bool kill = false;
  Vec3f velocity{0.0f, 0.0f, 0.0f};          // m/s
  Vec3f angular_velocity{0.0f, 0.0f, 0.0f};  // rad/s about the centre

  [[nodiscard]] bool moves() const noexcept { return velocity != Vec3f::Zero() || angular_velocity != Vec3f::Zero(); }
};

// Distance and normal from the particles' side.
[[nodiscard]] SurfaceDistance surface_distance(const Collider& collider, const Vec3f& p) noexcept;
// When the segment p0 + t s, t in [0, 1], first enters the solid (0 if p0 is in it), or kNoHit.
[[nodiscard]] float segment_entry(const Collider& collider, const Vec3f& p0, const Vec3f& s) noexcept;
// Where the surface can be; unbounded for a container.
[[nodiscard]] Aabb bounds(const Collider& collider) noexcept;
// The point the collider turns about and that move_to places.
[[nodiscard]] Vec3f centre(const ColliderShape& shape) noexcept;
// Places the shape's centre at `to` and turns it by `turn` about its centre (boxes and
// capsules and level sets turn; spheres and height fields only move).
void move_shape(ColliderShape& shape, const Vec3f& to, const Eigen::Matrix3f& turn) noexcept;
// The turn w h over a step: about w's axis by |w| h.
[[nodiscard]] Eigen::Matrix3f turn_over(const Vec3f& angular_velocity, float h) noexcept;
// A kinematic collider's motion over a step of h seconds: x += v h, turned by w h about its
// centre. Every copy of a collider moved by this, step for step, stands in the same place.
void move_kinematically(Collider& collider, float h) noexcept;

}  // namespace plume
