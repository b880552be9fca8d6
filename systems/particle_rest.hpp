#pragma once
// Particles at rest: particles that lie still on a rough plane or a rough collider skip the
// fields and the integrator between checks, and wake when a check finds them moving.
//
// A particle that lies on a plane with friction, v = 0, and whose fields push it into the
// plane no harder along it than friction holds (|a_T| <= mu |a_N|, a_N into the plane) ends an
// Euler or symplectic Euler step where it began, with v = 0: v' = h a, the contact removes
// v'_N without a bounce (it rests), friction removes v'_T whole, and static friction puts it
// back where the step began (core/plane_collider.hpp). The same holds on a collider that
// does not move, at its normal where the particle lies (core/colliders/collider_contact.hpp).
// Stepping it is work for nothing, and the fields (curl noise above all) and a collider's
// narrow phase are most of a step's work. So in each tile (256 particles) the particles
// still (v = 0 exactly) that lie on one of the rough planes or within epsilon of a rough,
// static collider skip integrate and collide, and only age, unless a collider whose bounds
// reach them could move them (it moves, it drains, they lie inside it, or it is smooth:
// ColliderSet::hold_at). The others are gathered into a packed run of their own, stepped,
// and put back; a tile with none awake skips both phases.
// A tile where fewer than a quarter rest is stepped in full, as at a check: packing would
// cost more than resting saves.
//
// The wake rule: every `check_every` steps each tile is stepped in full all the same, tiles
// staggered by their index so that the checks spread over the steps. A particle whose fields
// have grown strong enough to slide or lift it (a gust) wakes at its tile's next check: at most
// check_every - 1 steps late, so a particle starts to slide that many steps late, and lies
// that far behind a run in which nothing rests, at most (check_every - 1) h times the speed it slides
// at. Where friction holds at every check (snow under a breeze), a resting particle never
// moves in either run, and the states are bit for bit the same.
//
// Whether a particle rests is read off the state alone (velocities, the contacts classified
// before the step, the colliders' poses and motion) and the step count, so a resumed run rests exactly where an uninterrupted
// one does, and the fixed tiles give the same answer at any thread count.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/colliders/collider_set.hpp"
#include "core/particle_span.hpp"
#include "core/plane_collider.hpp"

namespace plume {

// A still particle's ColliderSet::hold_at, kept with where it was asked and the set's
// generation: a particle that lies still is asked the same question step after step, and
// the answer depends on nothing else.
struct HoldMemo {
  float x = 0.0f, y = 0.0f, z = 0.0f;
  std::uint32_t generation = 0;  // 0: nothing kept
  ColliderSet::Hold hold = ColliderSet::Hold::none;
};

// Lists in `awake` (room for tile.n) the span's particles that are not lying still on one of
// the planes with friction or on a rough collider, as `colliders` (null without any) decide
// near them, in order, and returns how many; contact[p] is plane p's classification of the
// span (classify_contacts). With colliders, memo (one for each of the span's particles, or
// null) keeps their answers for the next step.
std::size_t list_awake(const ParticleSpan& tile, std::span<const Plane> planes,
                       std::span<const std::uint32_t* const> contact, const ColliderSet* colliders,
                       HoldMemo* memo, std::uint32_t* awake) noexcept;

// Whether the tile starting at pool index `first` (a multiple of `tile`) is checked, stepped
// in full, at step number `step`.
[[nodiscard]] constexpr bool rest_checked(std::uint64_t step, std::size_t first, std::size_t tile,
                                          std::uint32_t check_every) noexcept {
  return (step + first / tile) % check_every == 0;
}

}  // namespace plume
