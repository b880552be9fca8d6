#pragma once
// Two unit vectors that complete a unit n to a right-handed orthonormal basis (t, b, n),
// branch-free but for the sign (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
#include <cmath>

#include "core/vec3.hpp"

namespace plume {

struct TangentFrame {
  Vec3f t, b;
};

inline TangentFrame tangent_frame(const Vec3f& n) noexcept {
  const float sign = std::copysign(1.0f, n.z());
  const float a = -1.0f / (sign + n.z());
  const float c = n.x() * n.y() * a;
  return {Vec3f(1.0f + sign * n.x() * n.x() * a, sign * c, -sign * n.x()),
          Vec3f(c, sign + n.y() * n.y() * a, -n.y())};
}

}  // namespace plume
