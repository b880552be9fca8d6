#include "core/colliders/collider_set.hpp"

#include <algorithm>
#include <atomic>

#include "core/colliders/collider_contact.hpp"
#include "core/colliders/signed_distance.hpp"

namespace plume {

ColliderSet::ColliderSet(std::vector<Collider> colliders) {
  for (Collider& c : colliders) add(std::move(c));
}

void ColliderSet::add(Collider collider) {
  kills_ = kills_ || collider.kill;
  colliders_.push_back(std::move(collider));
  displacement_.push_back(Vec3f::Zero());
  placed_.push_back(Vec3f::Zero());
  dirty_ = true;
}

void ColliderSet::place(std::size_t i, const Vec3f& to, const Eigen::Matrix3f& turn, const Vec3f& velocity) {
  Collider& c = colliders_[i];
  placed_[i] += to - centre(c.shape);
  move_shape(c.shape, to, turn);
  c.velocity = velocity;
  dirty_ = true;  // a turn in place moves no centre, but changes the bounds
}

void ColliderSet::settle() noexcept {
  std::fill(placed_.begin(), placed_.end(), Vec3f::Zero());
  dirty_ = true;
}

// The broad phase is rebuilt before the next step from the pose, as after any change.
void ColliderSet::restore_pose(std::size_t i, const ColliderShape& shape, const Vec3f& velocity,
                               const Vec3f& angular_velocity, const Vec3f& placed) {
  colliders_[i].shape = shape;
  placed_[i] = placed;
  colliders_[i].velocity = velocity;
  colliders_[i].angular_velocity = angular_velocity;
  dirty_ = true;
}

void ColliderSet::advance(float h) {
  bool moving = false;
  for (std::size_t i = 0; i < colliders_.size(); ++i) {
    Collider& c = colliders_[i];
    const Vec3f step = c.velocity * h;
    move_kinematically(c, h);
    // A placement since the last step is part of this one's motion.
    displacement_[i] = placed_[i] + step;
    placed_[i] = Vec3f::Zero();
    moving = moving || c.moves() || displacement_[i] != Vec3f::Zero();
  }
  // Swept bounds grow while a collider moves and shrink back once it has stopped.
  if (moving || was_moving_ || dirty_) rebuild();
  was_moving_ = moving;
}

void ColliderSet::rebuild() {
  swept_.resize(colliders_.size());
  for (std::size_t i = 0; i < colliders_.size(); ++i) {
    const Aabb now = bounds(colliders_[i]);
    const Aabb before{now.lo - displacement_[i], now.hi - displacement_[i]};
    swept_[i] = now.unbounded() ? now : now.merged(before).grown(colliders_[i].epsilon);
  }
  grid_.build(swept_);
  // A terrain at rest is met only as high as it rises under each cell (the smaller shapes a
  // cell's box already cuts closely, and a moving one is met anywhere it sweeps).
  const auto terrain_at_rest = [&](std::size_t i) -> const HeightField* {
    const Collider& c = colliders_[i];
    const auto* field = std::get_if<HeightField>(&c.shape);
    return field != nullptr && !c.inside && !c.moves() && displacement_[i] == Vec3f::Zero() ? field : nullptr;
  };
  bool any = false;
  for (std::size_t i = 0; i < colliders_.size(); ++i) any = any || terrain_at_rest(i) != nullptr;
  if (any) {
    grid_.tighten([&](std::uint32_t i, const Aabb& part) {
      const HeightField* field = terrain_at_rest(i);
      return field != nullptr ? bounds_within(*field, colliders_[i].epsilon, part) : part;
    });
  }
  dirty_ = false;
  // Every set's every rebuild gets a number no other has had.
  static std::atomic<std::uint32_t> rebuilds{0};
  generation_ = rebuilds.fetch_add(1, std::memory_order_relaxed) + 1;
}

ColliderSet::Hold ColliderSet::hold_at(const Vec3f& p) const noexcept {
  Hold hold = Hold::none;
  grid_.visit(Aabb{p, p}, [&](std::uint32_t k) {
    if (hold == Hold::stirred) return;
    const Collider& c = colliders_[k];
    if (c.kill || c.moves() || displacement_[k] != Vec3f::Zero()) {
      hold = Hold::stirred;
      return;
    }
    const float d = signed_distance(c, p);
    if (!(d >= -c.epsilon)) {
      hold = Hold::stirred;  // inside it (or NaN)
    } else if (d < c.epsilon) {
      hold = c.friction > 0.0f ? Hold::held : Hold::stirred;
    }
  });
  return hold;
}

// Steps that reach no collider's bounds are most steps: a branch-free test against the broad
// phase's domain lists a group's particles that do, and only those walk the grid (a branch
// per particle would be mispredicted half the time where the domain's edge cuts a group).
constexpr std::size_t kGroup = 16;

std::size_t ColliderSet::collide(const ParticleSpan& now, const ParticleSpan& start, std::uint8_t* dying,
                                const ContactSink* sink) const noexcept {
  const Aabb& domain = grid_.domain();
  const bool everywhere = grid_.has_unbounded();
  std::size_t contacts = 0;
  const auto collide_one = [&](std::size_t i) {
    const ParticleState began{{start.x[i], start.y[i], start.z[i]}, {start.vx[i], start.vy[i], start.vz[i]}};
    ParticleState state{{now.x[i], now.y[i], now.z[i]}, {now.vx[i], now.vy[i], now.vz[i]}};
    bool touched = false;
    bool stuck = false;
    grid_.visit(Aabb::around(began.position, state.position), [&](std::uint32_t k) {
      if (dying[i] != 0 || stuck) return;
      Impact impact{};
      bool impacted = false;
      const ContactResult result = collide_particle(colliders_[k], displacement_[k], began, state,
                                                    sink ? &impact : nullptr, &impacted);
      if (result == ContactResult::killed) dying[i] = 1;
      touched = touched || result != ContactResult::none;
      if (impacted) stuck = react_to_impact(*sink, i, k, impact, state, dying);
    });
    if (!touched) return;
    ++contacts;
    now.x[i] = state.position.x();
    now.y[i] = state.position.y();
    now.z[i] = state.position.z();
    now.vx[i] = state.velocity.x();
    now.vy[i] = state.velocity.y();
    now.vz[i] = state.velocity.z();
  };
  const float lx = domain.lo.x(), ly = domain.lo.y(), lz = domain.lo.z();
  const float hx = domain.hi.x(), hy = domain.hi.y(), hz = domain.hi.z();
  const float* x = now.x;
  const float* y = now.y;
  const float* z = now.z;
  const float* x0 = start.x;
  const float* y0 = start.y;
  const float* z0 = start.z;
  for (std::size_t group = 0; group < now.n; group += kGroup) {
    const std::size_t count = std::min(now.n - group, kGroup);
    if (everywhere) {
      for (std::size_t i = group; i < group + count; ++i) collide_one(i);
      continue;
    }
    // Whether the steps reach the domain, first for the whole group at once (a loop without
    // branches, vectorised), then, where some do, which, listed without a branch.
    std::uint32_t reach[kGroup];
    std::uint32_t any = 0;
    for (std::size_t g = 0; g < count; ++g) {
      const std::size_t i = group + g;
      const std::uint32_t in = static_cast<std::uint32_t>(std::max(x[i], x0[i]) >= lx) &
                               static_cast<std::uint32_t>(std::min(x[i], x0[i]) <= hx) &
                               static_cast<std::uint32_t>(std::max(y[i], y0[i]) >= ly) &
                               static_cast<std::uint32_t>(std::min(y[i], y0[i]) <= hy) &
                               static_cast<std::uint32_t>(std::max(z[i], z0[i]) >= lz) &
                               static_cast<std::uint32_t>(std::min(z[i], z0[i]) <= hz);
      reach[g] = in;
      any |= in;
    }
    if (any == 0) continue;
    // Then, of those, the ones whose steps may meet a collider's bounds in their cell.
    grid_.screen(x0 + group, y0 + group, z0 + group, x + group, y + group, z + group, count, reach);
    std::uint32_t near[kGroup];
    std::size_t nearby = 0;
    for (std::size_t g = 0; g < count; ++g) {
      near[nearby] = static_cast<std::uint32_t>(group + g);
      nearby += reach[g];
    }
    for (std::size_t k = 0; k < nearby; ++k) collide_one(near[k]);
  }
  return contacts;
}

}  // namespace plume
