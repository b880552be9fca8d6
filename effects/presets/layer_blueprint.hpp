#pragma once
// One pool of a preset effect, as the preset describes it before anything is allocated: its
// columns and capacity, what acts on it, and what fills it (an emitter, and the pool that
// its deaths burst into). Fireworks have two layers, rockets bursting into sparks; smoke,
// fire and snow one each; an "on_collision" (fireworks: "spark_on_collision") with children
// adds one for them.
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include <plume/sprite_shape.hpp>
#include <plume/trail_look.hpp>

#include "core/colliders/collider.hpp"
#include "core/forces/force_field.hpp"
#include "core/particle_pool.hpp"
#include "core/plane_collider.hpp"
#include "emitters/death_burst.hpp"
#include "emitters/emitter.hpp"
#include "emitters/impact_burst.hpp"
#include "systems/particle_model.hpp"

namespace plume {

struct LayerBlueprint {
  std::string name;  // "sparks"
  PoolDescription pool;
  ParticleModel model;
  std::optional<Emitter> emitter;
  std::optional<DeathBurst> death_burst;  // each death bursts into layer burst_target
  std::size_t burst_target = 0;
  // "on_collision": how particles react to impacts, the impacts a step keeps (at most
  // contact_budget), and the layer they burst into (effects/presets/on_collision.hpp).
  std::optional<ContactReaction> reaction;
  std::size_t contact_budget = 0;
  std::optional<ImpactBurst> impact_burst;  // each kept impact bursts into layer impact_target
  std::size_t impact_target = 0;
  float stretch = 0.0f;  // s: the renderer draws streaks over this long a path; 0 round sprites
  SpriteShape sprite = SpriteShape::round;  // the sprites' texture
  bool lit = false;                         // shaded by the scene's light, with shadows
  TrailLook trail;      // the ribbon the renderer draws behind each particle
};

// What a preset needs from the scene to lay out its layers.
struct BlueprintContext {
  std::span<const ForceField> shared_forces;  // act before the preset's own (shared_forces.hpp)
  std::span<const Plane> shared_planes;       // collide before the preset's own
  double dt = 1.0 / 240.0;                    // the step pools are sized for
  std::uint32_t noise_seed = 1;               // for the effect's turbulence
  std::span<const Collider> shared_colliders;  // collide after the planes
};

}  // namespace plume
