#pragma once
// The signed distance alone, from the particles' side, for the narrow phase's tests that need
// no normal: a level set's costs one trilinear lookup, its normal six more.
#include <variant>

#include "core/colliders/collider.hpp"

namespace plume {

[[nodiscard]] float level_set_distance(const LevelSet& level_set, const Vec3f& p) noexcept;

[[nodiscard]] inline float signed_distance(const Collider& c, const Vec3f& p) noexcept {
  if (const auto* level_set = std::get_if<LevelSet>(&c.shape)) {
    const float d = level_set_distance(*level_set, p);
    return c.inside ? -d : d;
  }
  return surface_distance(c, p).distance;
}

}  // namespace plume
