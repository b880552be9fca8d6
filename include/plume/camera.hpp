#pragma once
// Where a scene is seen from: a pinhole camera at `eye` looking at `target`, `up` giving the
// roll, with a vertical field of view in degrees. A scene file's "camera" fills one for the
// renderer; a game sets its own with World::set_view so that culling follows the player.
#include <plume/float3.hpp>

namespace plume {

struct Camera {
  Float3 eye{0.0f, 2.0f, 10.0f};
  Float3 target{0.0f, 2.0f, 0.0f};
  Float3 up{0.0f, 1.0f, 0.0f};  // unit length
  float fov_degrees = 45.0f;    // in (0, 180)
};

}  // namespace plume
