#pragma once
// The camera the renderer tests look through: from 10 m in front of the origin, down -z,
// y up, a 45 degree field of view; level with a ground plane through the origin, which it
// therefore sees edge on.
#include <plume/camera.hpp>

namespace plume::testing_support {

inline Camera front_camera() {
  Camera camera;
  camera.eye = {0.0f, 0.0f, 10.0f};
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.up = {0.0f, 1.0f, 0.0f};
  camera.fov_degrees = 45.0f;
  return camera;
}

}  // namespace plume::testing_support
