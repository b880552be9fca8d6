#pragma once
#include <cmath>
#include <cstdint>

#include "core/vec3.hpp"

namespace plume {

// The lecture's damped spring between particles a and b. With l = x_a - x_b and
// l' = v_a - v_b,
//   f_a = -[ k_s (|l| - r) + k_d (l' . l) / |l| ] l / |l|,   f_b = -f_a,
// so the pair's momentum is untouched (Newton's third law). Coincident particles give no
// direction and no force.
struct DampedSpring {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  float rest_length = 1.0f;
  float stiffness = 1.0f;  // k_s, N/m
  float damping = 0.0f;    // k_d, N s/m
};

// Force on particle a.
inline Vec3f spring_force(const DampedSpring& s, const Vec3f& xa, const Vec3f& xb, const Vec3f& va,
                          const Vec3f& vb) {
  const Vec3f l = xa - xb;
  const float length = l.norm();
  if (!(length > 0.0f)) return Vec3f::Zero();
  const Vec3f dir = l / length;
  const float magnitude = s.stiffness * (length - s.rest_length) + s.damping * (va - vb).dot(dir);
  return -magnitude * dir;
}

}  // namespace plume
