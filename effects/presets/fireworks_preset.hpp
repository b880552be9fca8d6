#pragma once
// The "fireworks" preset: rockets launched upwards from a pad that, when their fuse (their
// lifetime) runs out, burst into a shell of sparks; the sparks inherit part of the rocket's
// velocity, fall under gravity and drag, and fade out. Drawn additively. Two layers: the
// rockets' pool keeps its deaths, and each death bursts into the sparks' pool
// (emitters/death_burst.hpp); a spark_on_collision that throws off children adds a third, theirs.
// Parameters and their defaults:
//   rate 1.5 rockets/s, bursts [] (extra rockets at once), lifetime [1.2, 1.6] s (the fuse),
//   shape disc of radius 1 facing up (the pad), direction up, spread 12 deg,
//   speed [18, 24] m/s, inherit 0,
//   rocket_colour [1, 0.8, 0.5], rocket_size 0.15 m, rocket_drag 0.05,
//   sparks 150 per rocket, spark_speed [5, 7] m/s, spark_inherit 0.3,
//   spark_lifetime [1.2, 2] s, spark_size [0.05, 0.08] m, spark_drag 1.2,
//   spark_colours [[1, 0.25, 0.2], [0.3, 1, 0.35], [0.35, 0.5, 1], [1, 0.85, 0.3],
//                  [0.9, 0.4, 1], [1, 1, 1]] (one per shell),
//   spark_alpha_over_life [[0, 1], [0.6, 0.8], [1, 0]], spark_stretch 0 s (round sparks),
//   rocket_trail and spark_trail {"length": 0} (none),
//   spark_separation none ({"radius": r, "stiffness": k}: separation between sparks,
//   core/forces/separation.hpp), spark_on_collision none (an "on_collision" object,
//   effects/presets/on_collision.hpp: sparks hitting a scene plane or collider die, stick or
//   throw off children), gravity [0, -9.81, 0], max_particles 50000 (per layer),
//   blend additive.
// Rockets and sparks have unit mass; drag is f = -k v.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <plume/blend_mode.hpp>
#include <plume/trail_look.hpp>

#include "core/forces/separation.hpp"
#include "core/vec3.hpp"
#include "effects/presets/layer_blueprint.hpp"
#include "effects/presets/on_collision.hpp"
#include "effects/presets/preset_parameter.hpp"
#include "effects/scene/parameter_values.hpp"
#include "effects/scene/trail_values.hpp"

namespace plume {

struct FireworksParameters {
  double rate = 1.5;
  std::vector<Burst> bursts;
  FloatRange lifetime{1.2f, 1.6f};
  SpawnShape shape = DiscShape{1.0f, {0.0f, 1.0f, 0.0f}};
  Vec3f direction{0.0f, 1.0f, 0.0f};
  float spread = 12.0f;
  FloatRange speed{18.0f, 24.0f};
  float inherit = 0.0f;
  Vec3f rocket_colour{1.0f, 0.8f, 0.5f};
  float rocket_size = 0.15f;
  float rocket_drag = 0.05f;
  std::uint32_t sparks = 150;
  FloatRange spark_speed{5.0f, 7.0f};
  float spark_inherit = 0.3f;
  FloatRange spark_lifetime{1.2f, 2.0f};
  FloatRange spark_size{0.05f, 0.08f};
  float spark_stretch = 0.0f;
  TrailLook rocket_trail;
  TrailLook spark_trail;
  float spark_drag = 1.2f;
  std::vector<Vec3f> spark_colours = {{1.0f, 0.25f, 0.2f}, {0.3f, 1.0f, 0.35f}, {0.35f, 0.5f, 1.0f},
                                      {1.0f, 0.85f, 0.3f}, {0.9f, 0.4f, 1.0f},  {1.0f, 1.0f, 1.0f}};
  LifeCurve spark_alpha_over_life = LifeCurve().add_key(0.0f, {1.0f}).add_key(0.6f, {0.8f}).add_key(1.0f, {0.0f});
  std::optional<Separation> spark_separation;
  std::optional<OnCollision> spark_on_collision;
  Vec3f gravity{0.0f, -9.81f, 0.0f};
  std::uint64_t max_particles = 50000;
  BlendMode blend = BlendMode::additive;
};

std::span<const PresetParameter<FireworksParameters>> fireworks_parameters();

// Two layers, "rockets" (bursting on death into layer 1) and "sparks", and for a
// spark_on_collision with children a third, named by its "spawn", that sparks' impacts burst
// into. The sparks' pool is sized for every rocket that can die within a spark's lifetime
// (emitters/pool_capacity.hpp); the children's is the reaction's max_particles.
std::vector<LayerBlueprint> fireworks_layers(const FireworksParameters& p, const BlueprintContext& context);

}  // namespace plume
