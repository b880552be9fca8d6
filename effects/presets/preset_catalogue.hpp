#pragma once
// The presets a scene can name, with their parameters: for `plume effects` (defaults) and
// `plume check` (the values one scene's effect ends up with).
#include <nlohmann/json.hpp>

#include <string_view>
#include <vector>

#include "effects/scene/effect_spec.hpp"

namespace plume {

struct ParameterValue {
  std::string_view name;
  std::string_view meaning;
  nlohmann::ordered_json value;
};

struct PresetEntry {
  std::string_view type;
  std::string_view summary;
  std::vector<ParameterValue> defaults;
};

// smoke, fire, snow, fireworks, cloth, jello, each with every parameter at its default.
std::vector<PresetEntry> preset_catalogue();

// The parameters of a preset effect as the scene left them; empty for "particles".
std::vector<ParameterValue> parameter_values(const EffectSpec& effect);

}  // namespace plume
