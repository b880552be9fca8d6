#pragma once
// What acts on a pool of particles: per-particle force fields, springs that couple
// particles, and planes to collide with.
#include <vector>

#include "core/forces/force_field.hpp"
#include "core/forces/spring_set.hpp"
#include "core/plane_collider.hpp"

namespace plume {

struct ParticleModel {
  std::vector<ForceField> forces;
  SpringSet springs;
  std::vector<Plane> planes;
};

}  // namespace plume
