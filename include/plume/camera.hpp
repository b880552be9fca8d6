#pragma once
// Where a scene is seen from, kept for the renderer: a pinhole camera at `eye` looking at
// `target`, `up` giving the roll, with a vertical field of view in degrees.
#include "core/vec3.hpp"

namespace plume {

struct Camera {
  Vec3f eye{0.0f, 2.0f, 10.0f};
  Vec3f target{0.0f, 2.0f, 0.0f};
  Vec3f up{0.0f, 1.0f, 0.0f};    // unit length
  float fov_degrees = 45.0f;     // in (0, 180)
};

}  // namespace plume
