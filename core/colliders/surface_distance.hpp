#pragma once
// What every collider shape answers about a point: its signed distance to the surface
// (negative inside the solid) and the outward unit normal there (the distance's gradient).
// Segment queries answer the fraction t in [0, 1] of a step's segment p0 + t s at which it
// first enters the solid, or kNoHit: the step's whole path is tested, so nothing tunnels.
#include "core/vec3.hpp"

namespace plume {

struct SurfaceDistance {
  float distance = 0.0f;
  Vec3f normal{0.0f, 1.0f, 0.0f};
};

inline constexpr float kNoHit = 2.0f;

}  // namespace plume
