#pragma once
// A new particle's velocity: a direction uniform over the spherical cap within `spread` of
// the cone's axis, times a speed from a range, plus a share of the emitter's own velocity
//   v = s d + k v_emitter,   cos(theta) = 1 - u1 (1 - cos(spread)),  phi = 2 pi u2,
// (uniform on the cap because its area grows linearly in cos(theta)). spread 0 fires along
// the axis, 180 degrees in every direction.
#include "core/vec3.hpp"
#include "emitters/float_range.hpp"

namespace plume {

struct VelocityCone {
  Vec3f direction{0.0f, 1.0f, 0.0f};  // the cone's axis, unit length
  float spread_degrees = 0.0f;        // half-angle in [0, 180]
  FloatRange speed{0.0f, 0.0f};       // m/s
  float inherit = 0.0f;               // k: share of the emitter's velocity the particle keeps

  // For unit random numbers u1, u2 (direction) and u_speed.
  [[nodiscard]] Vec3f sample(float u1, float u2, float u_speed, const Vec3f& emitter_velocity) const noexcept;
};

// A unit direction within `spread_degrees` of the unit `axis`, uniform over the cap.
[[nodiscard]] Vec3f direction_in_cone(const Vec3f& axis, float spread_degrees, float u1, float u2) noexcept;

}  // namespace plume
