#pragma once
// A scene collider as a host draws it: its surface as triangles in world space, where the
// last step left it (a moving collider moves with its effects' copies). Spheres and capsules
// are tessellated at 24 segments around, boxes are their twelve face triangles, a height field
// is its grid of samples (at most 129 x 129 of them: a finer image is drawn at every k-th
// sample). A level set ("sdf") and a container ("inside") have no triangles: the one's surface
// is not extracted, the other is a room the camera is in.
#include <cstdint>
#include <span>
#include <string_view>

namespace plume {

struct ColliderView {
  std::string_view name;                      // the scene's "name", or empty
  std::span<const float> positions;           // x, y, z of each vertex, metres
  std::span<const std::uint32_t> triangles;  // three vertex indices each, into positions / 3
};

}  // namespace plume
