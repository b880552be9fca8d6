#include "systems/particle_rest.hpp"

#include <algorithm>

namespace plume {

namespace {

ColliderSet::Hold remembered_hold(const ColliderSet& colliders, const Vec3f& p, HoldMemo& memo) noexcept {
  const std::uint32_t generation = colliders.generation();
  if (memo.generation != generation || memo.x != p.x() || memo.y != p.y() || memo.z != p.z()) {
    memo = {p.x(), p.y(), p.z(), generation, colliders.hold_at(p)};
  }
  return memo.hold;
}

}  // namespace

std::size_t list_awake(const ParticleSpan& tile, std::span<const Plane> planes,
                       std::span<const std::uint32_t* const> contact, const ColliderSet* colliders,
                       HoldMemo* memo, std::uint32_t* awake) noexcept {
  constexpr std::uint32_t kOnIt = kInFront | kResting;
  // First whether each particle rests, in `awake` itself, in loops without branches that the
  // compiler vectorises: lying on some rough plane, and still.
  std::uint32_t* const rests = awake;
  std::fill(rests, rests + tile.n, 0u);
  for (std::size_t p = 0; p < planes.size(); ++p) {
    if (!(planes[p].friction > 0.0f)) continue;
    const std::uint32_t* c = contact[p];
    for (std::size_t i = 0; i < tile.n; ++i) rests[i] |= (c[i] & kOnIt) == kOnIt ? 1u : 0u;
  }
  for (std::size_t i = 0; i < tile.n; ++i) {
    rests[i] &= ((tile.vx[i] == 0.0f) & (tile.vy[i] == 0.0f) & (tile.vz[i] == 0.0f)) ? 1u : 0u;
  }
  // Near the colliders the colliders decide for a still particle: one that lies on a rough
  // static collider rests even off the planes, and one a collider could move does not.
  if (colliders != nullptr && !colliders->empty()) {
    const Aabb& reach = colliders->reach();
    for (std::size_t i = 0; i < tile.n; ++i) {
      const Vec3f p(tile.x[i], tile.y[i], tile.z[i]);
      if (!(tile.vx[i] == 0.0f && tile.vy[i] == 0.0f && tile.vz[i] == 0.0f)) continue;
      if (!reach.overlaps({p, p})) continue;
      const ColliderSet::Hold hold = memo != nullptr ? remembered_hold(*colliders, p, memo[i]) : colliders->hold_at(p);
      if (hold != ColliderSet::Hold::none) rests[i] = hold == ColliderSet::Hold::held ? 1u : 0u;
    }
  }
  // Then the awake ones listed over it, in place: entry i is read before any write reaches it.
  std::size_t count = 0;
  for (std::size_t i = 0; i < tile.n; ++i) {
    const std::uint32_t resting = rests[i];
    awake[count] = static_cast<std::uint32_t>(i);
    count += 1 - resting;
  }
  return count;
}

}  // namespace plume
