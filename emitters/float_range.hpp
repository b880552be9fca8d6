#pragma once
// A uniform distribution [lo, hi] of one attribute (a lifetime, a speed, a size), sampled
// from a unit random number so the draw stays a pure function of its key.
namespace plume {

struct FloatRange {
  float lo = 0.0f;
  float hi = 0.0f;

  // lo + (hi - lo) u for u in [0, 1).
  [[nodiscard]] constexpr float at(float u) const noexcept { return lo + (hi - lo) * u; }
};

}  // namespace plume
