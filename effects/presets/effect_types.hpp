#pragma once
// The one registry of effect types: every place that knows what a "type" can be (scene
// reading, `plume effects`, `plume check`, the World's default rules and its triggers)
// reads this table, so a new type is one entry here and the parser and parameters it names.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <plume/effect_rules.hpp>

#include "effects/presets/preset_catalogue.hpp"
#include "effects/scene/effect_spec.hpp"
#include "effects/scene/json_reader.hpp"
#include "effects/scene/named_choice.hpp"

namespace plume {

// Which placement keys an effect type takes.
enum class Placed {
  no,        // none: a "particles" effect says where each particle is
  window,    // position, velocity, start and end: the presets' emitters, which a World can trigger
  position,  // position and velocity only: cloth and jello, built with the scene
};

struct EffectType {
  // Reads the entry's own keys (the placement keys are read beside it).
  EffectKind (*parse)(const JsonObject& entry);
  Placed placed;
  std::string_view summary;  // for `plume effects`
  // Every parameter at its default, for `plume effects`; null for a type without a table.
  std::vector<ParameterValue> (*defaults)();
  CullPolicy cull;  // what default_rules gives it: fixed sets and fireworks stay in sync
};

// particles, smoke, fire, snow, fireworks, cloth, jello, fluid: the order `plume effects` lists them in.
std::span<const NamedChoice<EffectType>> effect_types();

// The type of this name, or null.
const EffectType* find_effect_type(std::string_view name);

// "smoke, fire, snow, fireworks": the types a World triggers as presets.
std::string triggerable_types();

}  // namespace plume
