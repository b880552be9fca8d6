#pragma once
// The "jello" effect: a spring-mass cube (systems/jello.hpp) of size^3 particles `spacing`
// apart, its lowest corner at the entry's "position", every particle starting at
// "velocity". It falls under the scene's forces and its own `gravity` (where the scene
// lists none: shared_forces.hpp), loses speed to `drag` (f = -k v) and collides with the
// scene's planes:
//   {"type": "jello", "name": "cube", "position": [-0.35, 2, -0.35], "size": 8}
// It is spawned with the scene and stepped until the end.
#include <cstdint>
#include <span>

#include "core/colliders/collider.hpp"
#include "core/vec3.hpp"
#include "effects/presets/preset_parameter.hpp"
#include "effects/scene/effect_placement.hpp"
#include "systems/jello.hpp"

namespace plume {

struct JelloParameters {
  std::uint32_t size = JelloDescription{}.size;
  float spacing = JelloDescription{}.spacing;
  float mass = JelloDescription{}.particle_mass;
  SpringParameters structural = JelloDescription{}.structural;
  SpringParameters shear = JelloDescription{}.shear;
  SpringParameters bend = JelloDescription{}.bend;
  Vec3f gravity{0.0f, -9.81f, 0.0f};
  float drag = 0.0f;
};

struct JelloEffect {
  JelloParameters parameters;
};

std::span<const PresetParameter<JelloParameters>> jello_parameters();

// Reads the parameters a "jello" entry overrides (the placement keys aside).
JelloEffect parse_jello_effect(const JsonObject& o);

ParticleSystem build_jello_system(const JelloEffect& effect, const EffectPlacement& placement,
                                  std::span<const ForceField> shared_forces, std::span<const Plane> shared_planes,
                                  std::span<const Collider> shared_colliders);

}  // namespace plume
