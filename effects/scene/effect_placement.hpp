#pragma once
// Where and when a preset effect runs: its emitter starts at `position` and moves at
// `velocity` (new particles inherit a share of it), and emits from `start` until `end`
// seconds of scene time. After `end` its particles live out their lifetimes; once the last
// has died the effect lets go of its memory.
#include <limits>

#include "core/vec3.hpp"

namespace plume {

struct EffectPlacement {
  Vec3f position{0.0f, 0.0f, 0.0f};
  Vec3f velocity{0.0f, 0.0f, 0.0f};  // m/s
  double start = 0.0;                // s, >= 0
  double end = std::numeric_limits<double>::infinity();  // s, > start

  // Where the emitter is at scene time t (>= start).
  [[nodiscard]] Vec3f position_at(double t) const {
    return position + velocity * static_cast<float>(t - start);
  }
};

}  // namespace plume
