#pragma once
// What acts on a pool of particles: per-particle force fields, springs that couple
// particles, planes and other colliders (core/colliders/) to collide with, and how particles look as they age (for pools that
// keep ages).
#include <vector>

#include "core/colliders/collider_set.hpp"
#include "core/forces/force_field.hpp"
#include "core/forces/spring_set.hpp"
#include "core/plane_collider.hpp"
#include "systems/attributes_over_life.hpp"

namespace plume {

struct ParticleModel {
  std::vector<ForceField> forces;
  SpringSet springs;
  std::vector<Plane> planes;
  ColliderSet colliders;  // after the planes
  AttributesOverLife look;
};

}  // namespace plume
