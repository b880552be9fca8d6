#pragma once
// A sub-emitter that fires on impact: every impact of a parent particle on a collider at
// min_speed or faster (core/colliders/contact_event.hpp) bursts into `count` children at
// the contact point, flying off the surface in a cone about its normal N,
//   v = s d,   d uniform on the cap within `spread` of N (emitters/velocity_cone.hpp),
// s a speed per child from a range: rain splashing, sparks thrown off the ground.
//
// Impacts come in pool order (ParticleSystem::contacts) and are burst in that order, and
// every child draws its numbers by its own serial, so the children are the same at any
// thread count.
#include <cstdint>
#include <limits>
#include <span>

#include "core/colliders/contact_event.hpp"
#include "core/particle_pool.hpp"
#include "emitters/emitter.hpp"
#include "emitters/float_range.hpp"
#include "emitters/spawn_attributes.hpp"

namespace plume {

struct ImpactBurst {
  std::uint32_t count = 4;        // children per impact
  FloatRange speed{1.0f, 2.0f};   // m/s
  float spread = 60.0f;           // half-angle about the normal, degrees, in [0, 90]
  float min_speed = 0.0f;         // slower impacts burst into nothing
  SpawnAttributes attributes;     // lifetime, colour, size, mass
};

// Bursts every impact at min_speed or faster into `children`, up to its capacity (the rest
// counted as its overflow) and `most` children in all; returns how many were spawned.
std::size_t burst_impacts(const ImpactBurst& burst, std::span<const ContactEvent> impacts, ParticlePool& children,
                          std::uint64_t seed, std::uint64_t most = std::numeric_limits<std::uint64_t>::max());

// Room for the children of a parent emitter whose every particle bursts once: its rate
// over a child's life, times the children per impact.
[[nodiscard]] std::uint64_t peak_impact_children(const Emitter& parent, const ImpactBurst& burst, double dt);

}  // namespace plume
