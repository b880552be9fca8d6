#pragma once
// What acts on a spring-mass effect (cloth, jello): the scene's forces, planes and colliders
// (a banner drapes over a rock, a jello lands on a roof), then the effect's own gravity (unless
// the scene lists one: shared_forces.hpp) and drag where it has them.
#include <span>
#include <vector>

#include "core/colliders/collider_set.hpp"
#include "core/forces/force_field.hpp"
#include "core/plane_collider.hpp"
#include "core/vec3.hpp"
#include "effects/presets/shared_forces.hpp"
#include "systems/particle_model.hpp"

namespace plume {

inline ParticleModel spring_effect_model(std::span<const ForceField> shared_forces, std::span<const Plane> shared_planes,
                                         std::span<const Collider> shared_colliders, const Vec3f& gravity, float drag) {
  std::vector<ForceField> own;
  if (gravity != Vec3f::Zero()) own.push_back(Gravity{gravity});
  if (drag > 0.0f) own.push_back(Drag{drag});
  ParticleModel model;
  model.forces = preset_forces(shared_forces, own);
  model.planes.assign(shared_planes.begin(), shared_planes.end());
  model.colliders = ColliderSet({shared_colliders.begin(), shared_colliders.end()});
  return model;
}

}  // namespace plume
