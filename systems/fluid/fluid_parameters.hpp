#pragma once
// What a fluid is made of and where it starts (systems/fluid/sph_fluid.hpp has its method).
#include <cstddef>

#include "core/vec3.hpp"

namespace plume {

struct FluidParameters {
  Vec3f block_min{0.0f, 0.0f, 0.0f};  // the block the fluid fills at the start, metres
  Vec3f block_max{1.0f, 1.0f, 1.0f};
  float spacing = 0.05f;              // between particles, and the smoothing length h
  float rest_density = 1000.0f;       // rho_0, kg/m^3
  float viscosity = 1.0e-3f;          // mu, Pa s (water: 1e-3)
  float artificial_viscosity = 0.05f; // alpha, dimensionless
  float sound_speed = 0.0f;           // c, m/s; 0 chooses 10 sqrt(2 |g| H)
  Vec3f gravity{0.0f, -9.81f, 0.0f};
};

// The most particles a fluid block may hold: 2^28, some 20 GB of pool and grid.
inline constexpr double kMaxFluidParticles = 268435456.0;

// How many particles fill the block: one per spacing^3 cell, placed at the cells' centres.
// Throws std::invalid_argument for an empty or inverted block, a spacing that is not
// positive, or more than kMaxFluidParticles.
std::size_t fluid_particle_count(const FluidParameters& p);

}  // namespace plume
