#include "effects/checkpoint/collider_poses.hpp"

#include <variant>

#include "effects/checkpoint/checkpoint_error.hpp"
#include "effects/checkpoint/vec3_bytes.hpp"

namespace plume {
namespace {


struct SavePose {
  ByteWriter& out;
  void operator()(const SolidSphere& s) const { put_vec3(out, s.centre); }
  void operator()(const SolidBox& b) const {
    put_vec3(out, b.centre);
    out.floats({b.rotation.data(), 9});
  }
  void operator()(const SolidCapsule& c) const {
    put_vec3(out, c.a);
    put_vec3(out, c.b);
  }
  void operator()(const HeightField& f) const { put_vec3(out, f.origin); }
  // The lattice is the scene's (read from its file); only where it stands and how it turns moves.
  void operator()(const LevelSet& l) const {
    put_vec3(out, l.centre);
    out.floats({l.rotation.data(), 9});
  }
};

struct RestorePose {
  ByteReader& in;
  void operator()(SolidSphere& s) const { get_vec3(in, s.centre); }
  void operator()(SolidBox& b) const {
    get_vec3(in, b.centre);
    in.floats({b.rotation.data(), 9});
  }
  void operator()(SolidCapsule& c) const {
    get_vec3(in, c.a);
    get_vec3(in, c.b);
  }
  void operator()(HeightField& f) const { get_vec3(in, f.origin); }
  void operator()(LevelSet& l) const {
    get_vec3(in, l.centre);
    in.floats({l.rotation.data(), 9});
  }
};

// The kind, pose and motion of one collider.
void save_pose(const Collider& c, ByteWriter& out) {
  out.u8(static_cast<std::uint8_t>(c.shape.index()));
  std::visit(SavePose{out}, c.shape);
  put_vec3(out, c.velocity);
  put_vec3(out, c.angular_velocity);
}

struct Pose {
  ColliderShape shape;
  Vec3f velocity, angular_velocity;
};

Pose restore_pose(const Collider& now, ByteReader& in) {
  if (in.u8() != now.shape.index()) throw CheckpointError("a collider of another shape: not this scene's state");
  Pose pose{now.shape, {}, {}};
  std::visit(RestorePose{in}, pose.shape);
  get_vec3(in, pose.velocity);
  get_vec3(in, pose.angular_velocity);
  return pose;
}

void check_count(std::size_t count, std::size_t scene) {
  if (count != scene) {
    throw CheckpointError(std::to_string(count) + " colliders where the scene has " + std::to_string(scene) +
                          ": not this scene's state");
  }
}

}  // namespace

void save_collider_poses(const ColliderSet& colliders, ByteWriter& out) {
  out.u64(colliders.colliders().size());
  for (std::size_t i = 0; i < colliders.colliders().size(); ++i) {
    save_pose(colliders.colliders()[i], out);
    put_vec3(out, colliders.placed(i));  // a move_collider jump the next step has yet to make
  }
}

void restore_collider_poses(ColliderSet& colliders, ByteReader& in) {
  const std::size_t count = in.count(1);
  check_count(count, colliders.colliders().size());
  for (std::size_t i = 0; i < count; ++i) {
    const Pose pose = restore_pose(colliders.colliders()[i], in);
    Vec3f placed;
    get_vec3(in, placed);
    colliders.restore_pose(i, pose.shape, pose.velocity, pose.angular_velocity, placed);
  }
}

void save_scene_collider_poses(std::span<const Collider> colliders, std::span<const Eigen::Matrix3f> turns,
                               ByteWriter& out) {
  out.u64(colliders.size());
  for (std::size_t i = 0; i < colliders.size(); ++i) {
    save_pose(colliders[i], out);
    out.floats({turns[i].data(), 9});
  }
}

void restore_scene_collider_poses(std::span<Collider> colliders, std::span<Eigen::Matrix3f> turns, ByteReader& in) {
  const std::size_t count = in.count(1);
  check_count(count, colliders.size());
  for (std::size_t i = 0; i < count; ++i) {
    Pose pose = restore_pose(colliders[i], in);
    colliders[i].shape = std::move(pose.shape);
    colliders[i].velocity = pose.velocity;
    colliders[i].angular_velocity = pose.angular_velocity;
    in.floats({turns[i].data(), 9});
  }
}

}  // namespace plume
