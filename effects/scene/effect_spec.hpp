#pragma once
// One entry of a scene's "effects": its name, type, placement and what kind of effect it
// is. Each kind is a description with its parser (particles_effect.hpp for "particles";
// the presets' parameter tables for smoke, fire, snow and fireworks; cloth_effect.hpp and
// jello_effect.hpp for the spring-mass "cloth" and "jello"); the registry of effect types
// (effects/presets/effect_types.hpp) maps type names to them.
//
// A preset entry takes the keys every preset takes, then any of its preset's parameters as
// overrides of the defaults:
//   {"type": "smoke", "name": "chimney", "position": [0, 5, 0], "velocity": [0, 0, 0],
//    "start": 0, "end": 10, "rate": 80, "wind": [1, 0, 0]}
#include <cstddef>
#include <string>
#include <variant>

#include "effects/presets/cloth_effect.hpp"
#include "effects/presets/emitter_effect.hpp"
#include "effects/presets/fireworks_preset.hpp"
#include "effects/presets/fluid_effect.hpp"
#include "effects/presets/jello_effect.hpp"
#include "effects/presets/particles_effect.hpp"
#include "effects/scene/effect_placement.hpp"
#include "effects/scene/json_reader.hpp"

namespace plume {

// The one-emitter presets, sharing EmitterEffectParameters.
enum class EmitterPreset { smoke, fire, snow };

struct EmitterEffect {
  EmitterPreset preset = EmitterPreset::smoke;
  EmitterEffectParameters parameters;
};

struct FireworksEffect {
  FireworksParameters parameters;
};

using EffectKind = std::variant<ParticlesEffect, EmitterEffect, FireworksEffect, ClothEffect, JelloEffect, FluidEffect>;

struct EffectSpec {
  std::string name;  // unique in its scene: letters, digits, '_', '-', '.'
  std::string type;  // "particles", "smoke", "fire", "snow", "fireworks", "cloth", "jello"
  EffectPlacement placement;  // presets: all of it; cloth and jello: position and velocity
  EffectKind kind;
};

// The defaults of a one-emitter preset.
EmitterEffectParameters preset_defaults(EmitterPreset preset);

// Reads entry `index` of "effects". "type" is required; "name" defaults to
// "<type><index>", e.g. "smoke0".
EffectSpec parse_effect(const JsonNode& node, std::size_t index);

}  // namespace plume
