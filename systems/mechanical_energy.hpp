#pragma once
// Measures of a particle system's state that tell whether a step stayed physical: its
// mechanical energy, its springs' largest stretch, and whether every number is finite.
#include "systems/particle_system.hpp"

namespace plume {

struct EnergyBreakdown {
  double kinetic = 0.0;    // sum of m v^2 / 2 over free particles
  double gravity = 0.0;    // sum of -m g . x for every Gravity field
  double springs = 0.0;    // sum of k_s (|l| - r)^2 / 2
  [[nodiscard]] double total() const { return kinetic + gravity + springs; }
};

EnergyBreakdown mechanical_energy(const ParticleSystem& system);

// The largest length / rest length over the springs (1 for a mesh at rest; 0 without springs).
double max_spring_stretch(const ParticleSystem& system);

// True when every live particle's position and velocity are finite.
bool state_is_finite(const ParticlePool& pool);

}  // namespace plume
