#include "emitters/spawn_shape.hpp"

#include <cmath>
#include <numbers>

#include "emitters/orthonormal_basis.hpp"

namespace plume {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

struct Sampler {
  float u1, u2, u3;

  Vec3f operator()(const PointShape&) const { return Vec3f::Zero(); }

  Vec3f operator()(const SphereShape& s) const {
    const float r = s.radius * std::cbrt(u1);
    const float z = 1.0f - 2.0f * u2;
    const float ring = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = kTwoPi * u3;
    return r * Vec3f(ring * std::cos(phi), ring * std::sin(phi), z);
  }

  Vec3f operator()(const BoxShape& s) const {
    return Vec3f(2.0f * u1 - 1.0f, 2.0f * u2 - 1.0f, 2.0f * u3 - 1.0f).cwiseProduct(s.half_extents);
  }

  Vec3f operator()(const DiscShape& s) const {
    const TangentFrame f = tangent_frame(s.normal);
    const float r = s.radius * std::sqrt(u1);
    const float phi = kTwoPi * u2;
    return r * (std::cos(phi) * f.t + std::sin(phi) * f.b);
  }

  Vec3f operator()(const ConeShape& s) const {
    const TangentFrame f = tangent_frame(s.axis);
    const float depth = s.height * std::cbrt(u1);
    const float r = depth * std::tan(s.angle_degrees * (std::numbers::pi_v<float> / 180.0f)) * std::sqrt(u2);
    const float phi = kTwoPi * u3;
    return depth * s.axis + r * (std::cos(phi) * f.t + std::sin(phi) * f.b);
  }
};

}  // namespace

Vec3f sample_shape(const SpawnShape& shape, float u1, float u2, float u3) noexcept {
  return std::visit(Sampler{u1, u2, u3}, shape);
}

}  // namespace plume
