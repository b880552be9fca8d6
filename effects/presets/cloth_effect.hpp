#pragma once
// The "cloth" effect: a spring-mass cloth (systems/cloth.hpp) of width x height particles
// `spacing` apart, its top-left particle at the entry's "position", its rows along
// "across" and its columns along "down", every free particle starting at "velocity". It
// falls under the scene's forces and its own `gravity` (where the scene lists none:
// shared_forces.hpp), loses speed to `drag` (f = -k v), collides
// with the scene's planes, and hangs from its pinned particles:
//   {"type": "cloth", "name": "banner", "position": [-1, 3, 0], "width": 24, "height": 16,
//    "pinned_corners": ["top_left", "top_right"], "stretch": {"ks": 5000, "kd": 1}}
// It is spawned with the scene and stepped until the end. Implicit Euler takes it at
// frame-sized steps; the explicit methods need steps below about 2 / sqrt(k / m).
#include <cstdint>
#include <span>
#include <vector>

#include "core/colliders/collider.hpp"
#include "core/vec3.hpp"
#include "effects/presets/preset_parameter.hpp"
#include "effects/scene/effect_placement.hpp"
#include "systems/cloth.hpp"

namespace plume {

struct ClothParameters {
  std::uint32_t width = ClothDescription{}.width;
  std::uint32_t height = ClothDescription{}.height;
  float spacing = ClothDescription{}.spacing;
  float mass = ClothDescription{}.particle_mass;
  Vec3f across = ClothDescription{}.across;
  Vec3f down = ClothDescription{}.down;
  SpringParameters stretch = ClothDescription{}.stretch;
  SpringParameters shear = ClothDescription{}.shear;
  SpringParameters bend = ClothDescription{}.bend;
  std::vector<ClothCorner> pinned_corners = ClothDescription{}.pinned_corners;
  std::vector<std::uint32_t> pinned;  // row * width + column
  Vec3f gravity{0.0f, -9.81f, 0.0f};
  float drag = 0.0f;
};

struct ClothEffect {
  ClothParameters parameters;
};

std::span<const PresetParameter<ClothParameters>> cloth_parameters();

// Reads the parameters a "cloth" entry overrides (the placement keys aside) and checks
// what no single key can: `down` perpendicular to `across`, pinned indices inside the grid.
ClothEffect parse_cloth_effect(const JsonObject& o);

// The cloth's particle system, spawned at the placement: the scene's forces, then gravity
// (unless the scene's include one) and drag; the scene's planes and colliders.
ParticleSystem build_cloth_system(const ClothEffect& effect, const EffectPlacement& placement,
                                  std::span<const ForceField> shared_forces, std::span<const Plane> shared_planes,
                                  std::span<const Collider> shared_colliders);

}  // namespace plume
