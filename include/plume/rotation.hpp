#pragma once
// An orientation as a unit quaternion w + x i + y j + z k (a turn of angle a about the unit
// axis u is w = cos(a/2), (x, y, z) = sin(a/2) u). The default is no turn.
namespace plume {

struct Rotation {
  float w = 1.0f;
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;

  friend constexpr bool operator==(const Rotation&, const Rotation&) = default;
};

}  // namespace plume
