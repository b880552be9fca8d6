#pragma once
// An axis-aligned box, the broad phase's unit: what a collider may touch during a step, and
// the stretch of space a particle's step swept.
#include <algorithm>
#include <limits>

#include "core/vec3.hpp"

namespace plume {

struct Aabb {
  Vec3f lo{0.0f, 0.0f, 0.0f};
  Vec3f hi{0.0f, 0.0f, 0.0f};

  // Everywhere: a container's solid is all the space outside it.
  [[nodiscard]] static Aabb everywhere() noexcept {
    const float big = std::numeric_limits<float>::max();
    return {Vec3f::Constant(-big), Vec3f::Constant(big)};
  }
  [[nodiscard]] static Aabb around(const Vec3f& a, const Vec3f& b) noexcept { return {a.cwiseMin(b), a.cwiseMax(b)}; }
  [[nodiscard]] bool unbounded() const noexcept { return lo.x() == -std::numeric_limits<float>::max(); }
  [[nodiscard]] bool overlaps(const Aabb& o) const noexcept {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
  [[nodiscard]] Aabb merged(const Aabb& o) const noexcept { return {lo.cwiseMin(o.lo), hi.cwiseMax(o.hi)}; }
  [[nodiscard]] Aabb grown(float margin) const noexcept {
    if (unbounded()) return *this;
    return {lo.array() - margin, hi.array() + margin};
  }
};

}  // namespace plume
