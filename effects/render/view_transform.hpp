#pragma once
// The scene camera as the renderer uses it: a look-at view and a perspective projection
//   view: world -> eye space, the eye at the origin looking down -z;
//   projection: vertical field of view fov, aspect width / height, depth in [near, far].
// A sprite of world diameter s at eye distance w covers s * pixels_per_metre / w pixels,
// pixels_per_metre = height / (2 tan(fov / 2)).
#include <Eigen/Core>

#include <plume/camera.hpp>

#include "core/vec3.hpp"

namespace plume {

struct ViewTransform {
  Eigen::Matrix4f view_projection;
  Vec3f eye;
  Vec3f forward;  // unit, from the eye towards the target
  float pixels_per_metre = 1.0f;
};

// Near and far planes of the depth range, metres from the eye.
inline constexpr float kNearPlane = 0.05f;
inline constexpr float kFarPlane = 1000.0f;

// The camera seen through a width x height image. A camera whose eye is its target, or whose
// up is along its line of sight, throws RenderError.
ViewTransform view_transform(const Camera& camera, int width, int height);

}  // namespace plume
