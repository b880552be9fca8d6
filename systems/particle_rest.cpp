#include "systems/particle_rest.hpp"

#include <algorithm>

namespace plume {

std::size_t list_awake(const ParticleSpan& tile, std::span<const Plane> planes,
                       std::span<const std::uint32_t* const> contact, const Aabb* colliders,
                       std::uint32_t* awake) noexcept {
  constexpr std::uint32_t kOnIt = kInFront | kResting;
  // First whether each particle rests, in `awake` itself, in loops without branches that the
  // compiler vectorises: lying on some rough plane, still, and clear of the colliders.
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
  if (colliders != nullptr) {
    const Vec3f& lo = colliders->lo;
    const Vec3f& hi = colliders->hi;
    for (std::size_t i = 0; i < tile.n; ++i) {
      const auto u = [](bool b) { return static_cast<std::uint32_t>(b); };  // | on 0/1 integers: no branch
      rests[i] &= u(tile.x[i] < lo.x()) | u(tile.x[i] > hi.x()) | u(tile.y[i] < lo.y()) | u(tile.y[i] > hi.y()) |
                  u(tile.z[i] < lo.z()) | u(tile.z[i] > hi.z());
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
