#pragma once
// A sub-emitter that fires on death: every particle of a parent pool that dies bursts into
// `count` children at the place it died, flying out in a shell,
//   v = s d_j + k v_parent,
// with d_j the j-th of `count` directions spread evenly over the sphere (a Fibonacci
// lattice, turned about the vertical by a random angle per burst so no two shells line up),
// s a speed per child from a range, and k the share of the parent's velocity the children
// keep. All children of one burst share one colour, picked from a palette by the parent's
// serial; the other attributes are drawn per child.
//
// Deaths come in the parent's index order (ParticleSystem::deaths) and are burst in that
// order, so children's serials, and so their random numbers, are the same for any threads.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/particle_pool.hpp"
#include "core/vec3.hpp"
#include "emitters/float_range.hpp"
#include "emitters/spawn_attributes.hpp"
#include "systems/particle_death.hpp"

namespace plume {

struct DeathBurst {
  std::uint32_t count = 100;        // children per death
  FloatRange speed{5.0f, 6.0f};     // m/s
  float inherit = 0.0f;             // k
  std::vector<Vec3f> palette;       // one colour per burst; empty: attributes' colour range
  SpawnAttributes attributes;       // lifetime, size, mass (and colour without a palette)
};

// Bursts every death into `children`, up to its capacity (the rest counted as its
// overflow) and to `most` children in all (the rest not asked for: a budget's limit);
// returns how many children were spawned.
std::size_t burst_deaths(const DeathBurst& burst, std::span<const ParticleDeath> deaths, ParticlePool& children,
                         std::uint64_t seed, std::uint64_t most = std::numeric_limits<std::uint64_t>::max());

}  // namespace plume
