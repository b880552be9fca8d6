#pragma once
// What acts on a pool of particles: per-particle force fields, forces between neighbours
// (separation, flocking), springs that couple particles, planes and other colliders
// (core/colliders/) to collide with, and how particles look as they age (for pools that
// keep ages).
#include <cstdint>
#include <optional>
#include <vector>

#include "core/colliders/collider_set.hpp"
#include "core/forces/force_field.hpp"
#include "core/forces/interaction_force.hpp"
#include "core/forces/spring_set.hpp"
#include "core/plane_collider.hpp"
#include "systems/attributes_over_life.hpp"
#include "systems/fluid/fluid_parameters.hpp"

namespace plume {

struct ParticleModel {
  std::vector<ForceField> forces;
  std::vector<InteractionForce> interactions;
  SpringSet springs;
  std::vector<Plane> planes;
  ColliderSet colliders;  // after the planes
  AttributesOverLife look;
  // A liquid: the particles are its SPH particles, and the fluid's method steps them instead of
  // the integrator (systems/fluid/sph_fluid.hpp), under its gravity and the planes.
  std::optional<FluidParameters> fluid;
  // Steps between checks of the tiles at rest on a rough plane, which skip the fields and the
  // integrator in between (systems/particle_rest.hpp); 0: none rests, every tile steps.
  std::uint32_t rest_check_every = 0;
};

}  // namespace plume
