#pragma once
// The forces between particles: each particle gathers from its neighbours within a radius
// (core/neighbours/neighbour_grid.hpp) into its own acceleration, so no thread count changes
// a sum. Unlike the fields of force_field.hpp they need every particle's position at once, so
// they run as a phase of their own over the whole pool (systems/interaction_step.hpp).
#include <algorithm>
#include <limits>
#include <span>
#include <variant>

#include "core/forces/flocking.hpp"
#include "core/forces/separation.hpp"

namespace plume {

using InteractionForce = std::variant<Separation, Flocking>;

[[nodiscard]] inline float interaction_radius(const InteractionForce& f) {
  return std::visit([](const auto& force) { return force.radius; }, f);
}

// The speed no particle may exceed: the least max_speed of the flocking forces, infinite
// when none limits it.
[[nodiscard]] inline float speed_limit(std::span<const InteractionForce> forces) {
  float limit = std::numeric_limits<float>::infinity();
  for (const InteractionForce& f : forces) {
    if (const auto* boids = std::get_if<Flocking>(&f)) limit = std::min(limit, boids->max_speed);
  }
  return limit;
}

}  // namespace plume
