#pragma once
// Hashes a pool's dynamic state: every live particle's position and velocity bits, taken in
// spawn-serial order so that the hash names the physical state, whatever order compaction
// left the particles in.
#include "core/particle_pool.hpp"
#include "core/state_hash.hpp"

namespace plume {

// Adds the pool's live particles to `hash`. Allocates an index buffer: not for the step.
void hash_pool(const ParticlePool& pool, StateHash& hash);

}  // namespace plume
