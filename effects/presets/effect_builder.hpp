#pragma once
// Turns a scene's effect description into the run-time Effect: a "particles", "cloth" or
// "jello" effect is spawned at once; a preset lays out its layers (nothing allocated until its start).
#include <cstdint>
#include <span>
#include <string_view>

#include "core/colliders/collider.hpp"
#include "core/forces/force_field.hpp"
#include "core/plane_collider.hpp"
#include "effects/presets/shared_forces.hpp"
#include "effects/scene/effect_spec.hpp"
#include "effects/world/effect.hpp"

namespace plume {

struct SceneContext {
  std::span<const ForceField> forces;  // the scene's, acting on every effect first
  std::span<const Plane> planes;       // the scene's, colliding with every effect first
  double dt = 1.0 / 240.0;
  std::uint64_t seed = 1;
  std::span<const Collider> colliders;  // the scene's, colliding with every effect after the planes
};

// The effect's random numbers are keyed by the scene's seed and the effect's name, so an
// effect draws the same particles whatever other effects the scene lists.
Effect build_effect(const EffectSpec& description, const SceneContext& scene);

// Where the gravities acting on the effect come from, for `plume check`'s warnings: the
// scene's, and the effect's own (a preset's non-zero "gravity", or a particles effect's list).
GravitySources gravity_sources(const EffectSpec& description, std::span<const ForceField> shared_forces);

// The random stream of the n-th trigger (from 0) of the effect `name`: keyed like
// build_effect's, so a triggered instance draws the same particles whatever else runs.
std::uint64_t trigger_seed(std::uint64_t scene_seed, std::string_view name, std::uint64_t n);

}  // namespace plume
