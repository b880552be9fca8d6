#include "effects/world/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "effects/scene/float3_conversion.hpp"

namespace plume {

bool sphere_in_view(const Camera& camera, float aspect, Vec3f centre, float radius, float max_distance) {
  const Vec3f eye = to_vec3f(camera.eye);
  const Vec3f to_centre = centre - eye;
  const float distance = to_centre.norm();
  if (distance - radius > max_distance) return false;
  if (distance <= radius) return true;  // the eye is inside the sphere
  const Vec3f axis = (to_vec3f(camera.target) - eye).normalized();
  const float half_fov = camera.fov_degrees * std::numbers::pi_v<float> / 360.0f;
  const float cone = std::atan(std::tan(half_fov) * std::sqrt(1.0f + aspect * aspect));
  const float off_axis = std::acos(std::clamp(axis.dot(to_centre) / distance, -1.0f, 1.0f));
  // The sphere reaches asin(r / d) beyond the direction of its centre.
  return off_axis <= cone + std::asin(radius / distance);
}

}  // namespace plume
