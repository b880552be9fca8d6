#pragma once
// Colliders in a checkpoint: where each one is and how it moves now. A kinematic collider's
// pose is the sum of its steps so far (x += v h, turned by w h), which no formula in time
// reproduces to the bit, so it is kept: per collider its shape's kind, its pose (a sphere's
// centre; a box's centre and rotation; a capsule's ends; a height field's origin), its
// velocity and its angular velocity. Sizes, grids and the response come from the scene.
#include <span>

#include "core/colliders/collider_set.hpp"
#include "effects/checkpoint/byte_stream.hpp"

namespace plume {

void save_collider_poses(const ColliderSet& colliders, ByteWriter& out);
// Throws CheckpointError when the checkpoint's colliders are not the scene's.
void restore_collider_poses(ColliderSet& colliders, ByteReader& in);

// The World's own copy of the scene's colliders, which has no jumps to make, and each one's
// orientation from where the scene placed it (World::move_collider's reference).
void save_scene_collider_poses(std::span<const Collider> colliders, std::span<const Eigen::Matrix3f> turns,
                               ByteWriter& out);
void restore_scene_collider_poses(std::span<Collider> colliders, std::span<Eigen::Matrix3f> turns, ByteReader& in);

}  // namespace plume
