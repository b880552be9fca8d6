#pragma once
// The W1 "rain" block: a deterministic lattice of unit-mass particles used by the
// throughput benchmarks and the determinism tests. Particle i sits at
//   x = (i mod 1000) 0.1 - 50,  y = 1 + (i mod 97) 0.1,  z = ((i div 1000) mod 1000) 0.1 - 50
// with velocity ((i mod 7) - 3, (i mod 11) - 5, (i mod 5) - 2), so neighbours differ and
// the block covers a 100 m x 100 m square up to ten metres high.
#include <cstddef>

#include "core/particle_pool.hpp"

namespace plume {

// Appends up to `count` rain-block particles (indices restart at 0 for each call); returns
// how many fitted.
std::size_t spawn_rain_block(ParticlePool& pool, std::size_t count);

}  // namespace plume
