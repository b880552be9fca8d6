#include "effects/scene/effect_spec.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "effects/presets/effect_types.hpp"
#include "effects/presets/fire_preset.hpp"
#include "effects/presets/smoke_preset.hpp"
#include "effects/presets/snow_preset.hpp"

namespace plume {
namespace {

EffectPlacement parse_placement(const JsonObject& o, Placed placed) {
  EffectPlacement p;
  if (placed == Placed::no) return p;
  p.position = o.get("position", p.position, &JsonNode::vec3);
  p.velocity = o.get("velocity", p.velocity, &JsonNode::vec3);
  if (placed == Placed::position) return p;
  p.start = o.get("start", p.start, &JsonNode::non_negative_number);
  if (const auto end = o.find("end")) {
    p.end = end->number();
    if (!(p.end > p.start)) {
      char start[32];
      std::snprintf(start, sizeof start, "%g", p.start);
      end->fail("expected an end after the start (" + std::string(start) + " s), got " + end->describe());
    }
  }
  return p;
}

// Names end up in CSV dumps and in calls from a host that picks an effect by name, so
// they stay plain words.
bool is_plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

}  // namespace

EmitterEffectParameters preset_defaults(EmitterPreset preset) {
  switch (preset) {
    case EmitterPreset::smoke: return smoke_defaults();
    case EmitterPreset::fire: return fire_defaults();
    case EmitterPreset::snow: return snow_defaults();
  }
  return smoke_defaults();
}

EffectSpec parse_effect(const JsonNode& node, std::size_t index) {
  const JsonObject o = node.object();
  const JsonNode type = o.at("type");
  const EffectType& kind = choose(type, "effect type", effect_types());
  EffectSpec effect{type.string() + std::to_string(index), type.string(),
                           parse_placement(o, kind.placed), kind.parse(o)};
  if (const auto name = o.find("name")) {
    effect.name = name->string();
    if (!is_plain_name(effect.name)) {
      name->fail("expected a name of letters, digits, '_', '-' and '.', got " + name->value().dump());
    }
  }
  return effect;
}

}  // namespace plume
