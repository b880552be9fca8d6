#include "emitters/velocity_cone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "emitters/orthonormal_basis.hpp"

namespace plume {

Vec3f direction_in_cone(const Vec3f& axis, float spread_degrees, float u1, float u2) noexcept {
  const float cos_spread = std::cos(spread_degrees * (std::numbers::pi_v<float> / 180.0f));
  const float cos_theta = 1.0f - u1 * (1.0f - cos_spread);
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  const float phi = 2.0f * std::numbers::pi_v<float> * u2;
  const TangentFrame f = tangent_frame(axis);
  return cos_theta * axis + sin_theta * (std::cos(phi) * f.t + std::sin(phi) * f.b);
}

Vec3f VelocityCone::sample(float u1, float u2, float u_speed, const Vec3f& emitter_velocity) const noexcept {
  return speed.at(u_speed) * direction_in_cone(direction, spread_degrees, u1, u2) + inherit * emitter_velocity;
}

}  // namespace plume
