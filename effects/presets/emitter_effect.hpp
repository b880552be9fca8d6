#pragma once
// The one-emitter presets, smoke, fire and snow: particles streamed from an emitter into
// moving air, lifted by buoyancy, swirled by curl noise, and looking their age. The three
// share these parameters and differ in their defaults (smoke_preset.hpp, fire_preset.hpp,
// snow_preset.hpp).
//
// Physics, in the order the forces act (after the scene's own):
//   gravity     f = m g, where the scene's forces list no gravity (shared_forces.hpp)
//   drag/wind   f = k (w(t) - v), drag towards the air's velocity w, which gusts:
//               w(t) = w (1 + A sin 2 pi f t)   (core/forces/wind.hpp)
//   buoyancy    f = m b up / (1 + age / t_c)      (core/forces/buoyancy.hpp)
//   turbulence  curl noise of eddy size L drifting with the wind, strength k u / m so that
//               the eddies carry particles at about u m/s (core/forces/curl_noise.hpp)
//   ground      an optional plane y = h; restitution 0 and high friction make it sticky.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <plume/blend_mode.hpp>
#include <plume/trail_look.hpp>

#include "core/vec3.hpp"
#include "effects/presets/layer_blueprint.hpp"
#include "effects/presets/on_collision.hpp"
#include "effects/presets/preset_parameter.hpp"
#include "effects/scene/parameter_values.hpp"
#include "effects/scene/trail_values.hpp"
#include "emitters/burst.hpp"
#include "emitters/float_range.hpp"
#include "emitters/spawn_shape.hpp"
#include "systems/life_curve.hpp"

namespace plume {

struct EmitterEffectParameters {
  // Emission.
  double rate = 0.0;  // particles per second
  std::vector<Burst> bursts;
  FloatRange lifetime{1.0f, 1.0f};  // s
  SpawnShape shape;
  Vec3f direction{0.0f, 1.0f, 0.0f};
  float spread = 0.0f;  // degrees
  FloatRange speed{0.0f, 0.0f};
  float inherit = 0.0f;
  float mass = 1.0f;
  // Look at birth and over life.
  ColourRange colour;
  float alpha = 1.0f;
  FloatRange size{0.1f, 0.1f};
  ColourRamp colour_over_life;
  LifeCurve alpha_over_life;
  LifeCurve size_over_life;
  float flicker = 0.0f;
  float flicker_rate = 8.0f;
  // Physics.
  Vec3f gravity{0.0f, 0.0f, 0.0f};
  float drag = 0.0f;
  Vec3f wind{0.0f, 0.0f, 0.0f};
  float gust_amplitude = 0.0f;
  float gust_frequency = 0.0f;
  float lift = 0.0f;
  float cooling_time = 1.0f;
  float turbulence = 0.0f;
  float turbulence_scale = 1.0f;
  std::uint32_t turbulence_every = 1;  // steps between evaluations of the curl noise, each a kick
  std::optional<float> ground;
  float ground_restitution = 0.0f;
  float ground_friction = 0.0f;
  std::optional<OnCollision> on_collision;  // impacts on colliders and planes: kill, stick, splash
  // Budget and blending.
  std::uint64_t max_particles = 10000;
  // Steps between checks of particles lying still on the ground, which skip the fields and the
  // integrator in between (systems/particle_rest.hpp); 0: every particle steps every step.
  std::uint32_t rest_check = 0;
  BlendMode blend = BlendMode::alpha;
  float stretch = 0.0f;
  SpriteShape sprite = SpriteShape::round;
  bool lit = false;
  TrailLook trail;
};

// The parameters every one-emitter preset takes, in the order `plume effects` lists them.
std::span<const PresetParameter<EmitterEffectParameters>> emitter_effect_parameters();

// The layer of a one-emitter effect (named after the preset), its pool sized from rate x
// longest lifetime plus the bursts, capped at max_particles.
LayerBlueprint emitter_effect_layer(std::string_view preset, const EmitterEffectParameters& p,
                                    const BlueprintContext& context);

}  // namespace plume
