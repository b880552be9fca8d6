#pragma once
// The triangles a collider's surface is drawn with (include/plume/collider_view.hpp), in world
// space at the shape's pose.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <plume/collider_view.hpp>

#include "core/colliders/collider.hpp"

namespace plume {

// Replaces `positions` (x, y, z a vertex) and `triangles` (three indices each) with the
// collider's surface. Keeps their buffers: a collider meshed again at another pose, with the
// same counts, allocates nothing.
void collider_mesh(const Collider& collider, std::vector<float>& positions, std::vector<std::uint32_t>& triangles);

// What places a shape: its centre, then its turn (a box's or level set's rotation, a capsule's
// ends); two poses of one shape are the same place when these are equal.
[[nodiscard]] std::array<float, 12> collider_pose(const ColliderShape& shape) noexcept;

// The views of a list of colliders (names and meshes), each meshed again only where it moved.
class ColliderViews {
 public:
  // After the first call for a list, a call for the same colliders allocates nothing.
  void update(std::span<const Collider> colliders);
  [[nodiscard]] std::span<const ColliderView> views() const noexcept { return views_; }

 private:
  struct Mesh {
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles;
    std::array<float, 12> pose{};  // where it was made
    bool made = false;
  };
  std::vector<Mesh> meshes_;
  std::vector<ColliderView> views_;
};

}  // namespace plume
