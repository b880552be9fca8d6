#pragma once
// The W1 rain workload of the design notes: unit masses under gravity and linear drag
// f = -0.1 v above a ground plane y = 0 with restitution 0.5 and no friction.
#include "emitters/rain_block.hpp"
#include "systems/particle_system.hpp"

namespace plume::testing {

inline constexpr double kW1Step = 1.0 / 240.0;

inline ParticleModel w1_model() {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Drag{0.1f}};
  Plane ground;
  ground.restitution = 0.5f;
  ground.friction = 0.0f;
  model.planes = {ground};
  return model;
}

inline ParticleSystem w1_system(std::size_t count) {
  ParticleSystem system({count, {}}, w1_model());
  spawn_rain_block(system.pool(), count);
  return system;
}

}  // namespace plume::testing
