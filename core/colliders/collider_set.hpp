#pragma once
// The colliders a particle system collides with, their motion and their broad phase.
//
// Before each step advance(h) moves the kinematic colliders (x += v h, turned by w h about
// their centres) and, if any moved, rebuilds the broad phase over their swept bounds (where
// they were and where they are, grown by epsilon): a collider at rest costs nothing per step.
// After the step collide() takes each particle's step segment through the grid to the
// colliders near it, in a fixed order, and resolves each contact (collider_contact.hpp). Each
// particle is its own: the result is the same for any split of the particles into runs.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/colliders/collider.hpp"
#include "core/colliders/collider_grid.hpp"
#include "core/colliders/contact_sink.hpp"
#include "core/particle_span.hpp"

namespace plume {

class ColliderSet {
 public:
  ColliderSet() = default;
  explicit ColliderSet(std::vector<Collider> colliders);

  [[nodiscard]] std::span<const Collider> colliders() const noexcept { return colliders_; }
  [[nodiscard]] bool empty() const noexcept { return colliders_.empty(); }
  [[nodiscard]] bool kills() const noexcept { return kills_; }
  void add(Collider collider);

  // Puts collider i's centre at `centre`, turns it by `turn` and gives it `velocity`, as a
  // host that moves it with a game object does. The jump counts as the next step's motion.
  void place(std::size_t i, const Vec3f& centre, const Eigen::Matrix3f& turn, const Vec3f& velocity);
  // Forgets the jumps placed since the last step: for a set that is not stepping yet (an
  // effect's blueprint), where a collider is placed is where it starts, not a motion.
  void settle() noexcept;

  // Sets collider i's shape (its pose), motion and jump placed since the last step as a
  // checkpoint held them, between steps.
  void restore_pose(std::size_t i, const ColliderShape& shape, const Vec3f& velocity, const Vec3f& angular_velocity,
                    const Vec3f& placed);
  // Collider i's jump by place() since the last step, which the next step counts as motion.
  [[nodiscard]] const Vec3f& placed(std::size_t i) const noexcept { return placed_[i]; }

  // Moves the kinematic colliders through a step of h seconds, before the step.
  void advance(float h);

  // After the step: particles of `now` that began it at `start` (the same particles, same
  // order). Marks killed particles in `dying` (one byte each). With a sink, records every
  // impact in it and applies its reaction. Returns the contacts.
  std::size_t collide(const ParticleSpan& now, const ParticleSpan& start, std::uint8_t* dying,
                      const ContactSink* sink = nullptr) const noexcept;

  // The colliders' part of the rest rule (systems/particle_rest.hpp) for a particle lying
  // still at p: `none` where no collider's bounds reach p; `held` where it lies within epsilon
  // of a rough collider (friction > 0) that does not move this step, and no collider near it
  // could move it; `stirred` where one could: one that moves, a drain, one it lies inside (the
  // step pushes it out), or a smooth one it touches (it may slide).
  enum class Hold : std::uint8_t { none, held, stirred };
  [[nodiscard]] Hold hold_at(const Vec3f& p) const noexcept;
  // Changes whenever anything hold_at reads may have changed (each rebuild of the broad
  // phase: a collider added, placed, moving or restored), to a number no set has had before,
  // so that a hold_at answer kept with it stays good while it is the same (0: never built).
  [[nodiscard]] std::uint32_t generation() const noexcept { return generation_; }

  // Where the colliders may act on a step (after advance(): their swept bounds, grown by
  // epsilon), and whether a container acts everywhere. A step outside it meets no collider.
  [[nodiscard]] const Aabb& reach() const noexcept { return grid_.domain(); }
  [[nodiscard]] bool reaches_everywhere() const noexcept { return grid_.has_unbounded(); }

  // The broad phase's cell count, for the benchmarks' report.
  [[nodiscard]] std::size_t grid_cells() const noexcept { return grid_.cells(); }

 private:
  void rebuild();

  std::vector<Collider> colliders_;
  std::vector<Vec3f> displacement_;  // each collider's motion over the current step
  std::vector<Vec3f> placed_;        // jumps by place() since the last step
  std::vector<Aabb> swept_;          // broad-phase bounds, rebuilt when something moves
  ColliderGrid grid_;
  std::uint32_t generation_ = 0;
  bool kills_ = false;
  bool dirty_ = true;        // the set changed: the grid needs a rebuild before the next collide
  bool was_moving_ = false;  // something moved in the last step: its swept bounds must shrink
};

}  // namespace plume
