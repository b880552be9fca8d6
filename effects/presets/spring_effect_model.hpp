#pragma once
// What acts on a spring-mass effect (cloth, jello): the scene's forces and planes, then the
// effect's own gravity and drag where it has them.
#include <span>

#include "core/forces/force_field.hpp"
#include "core/plane_collider.hpp"
#include "core/vec3.hpp"
#include "systems/particle_model.hpp"

namespace plume {

inline ParticleModel spring_effect_model(std::span<const ForceField> shared_forces, std::span<const Plane> shared_planes,
                                         const Vec3f& gravity, float drag) {
  ParticleModel model;
  model.forces.assign(shared_forces.begin(), shared_forces.end());
  if (gravity != Vec3f::Zero()) model.forces.push_back(Gravity{gravity});
  if (drag > 0.0f) model.forces.push_back(Drag{drag});
  model.planes.assign(shared_planes.begin(), shared_planes.end());
  return model;
}

}  // namespace plume
