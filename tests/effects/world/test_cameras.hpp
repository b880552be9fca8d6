#pragma once
// Two cameras the culling tests look with: from z = 10, down -z at the origin (kTowards),
// or down +z away from it (kAway).
#include <plume/camera.hpp>

namespace plume::testing_support {

inline Camera looking(float direction) {
  Camera camera;
  camera.eye = {0.0f, 2.0f, 10.0f};
  camera.target = {0.0f, 2.0f, 10.0f - direction};
  return camera;
}
inline const Camera kTowards = looking(1.0f);
inline const Camera kAway = looking(-1.0f);

}  // namespace plume::testing_support
