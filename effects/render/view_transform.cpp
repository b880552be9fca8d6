#include "effects/render/view_transform.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "effects/render/render_error.hpp"
#include "effects/scene/float3_conversion.hpp"

namespace plume {

ViewTransform view_transform(const Camera& camera, int width, int height) {
  const Vec3f eye = to_vec3f(camera.eye);
  const Vec3f line = to_vec3f(camera.target) - eye;
  if (!(line.norm() > 0.0f)) throw RenderError("the camera's eye and target are the same point");
  const Vec3f forward = line.normalized();
  const Vec3f side_raw = forward.cross(to_vec3f(camera.up));
  if (!(side_raw.norm() > 1e-6f)) throw RenderError("the camera's up is along its line of sight");
  const Vec3f side = side_raw.normalized();
  const Vec3f up = side.cross(forward);

  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -side.dot(eye);
  view(1, 3) = -up.dot(eye);
  view(2, 3) = forward.dot(eye);

  const float half_fov = 0.5f * camera.fov_degrees * std::numbers::pi_v<float> / 180.0f;
  const float focal = 1.0f / std::tan(half_fov);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
  projection(0, 0) = focal / aspect;
  projection(1, 1) = focal;
  projection(2, 2) = (kFarPlane + kNearPlane) / (kNearPlane - kFarPlane);
  projection(2, 3) = 2.0f * kFarPlane * kNearPlane / (kNearPlane - kFarPlane);
  projection(3, 2) = -1.0f;

  return {projection * view, eye, forward, 0.5f * static_cast<float>(height) * focal};
}

}  // namespace plume
