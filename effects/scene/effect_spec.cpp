#include "effects/scene/effect_spec.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "effects/presets/fire_preset.hpp"
#include "effects/scene/named_choice.hpp"
#include "effects/presets/smoke_preset.hpp"
#include "effects/presets/snow_preset.hpp"

namespace plume {
namespace {

// The keys every preset entry takes before its parameters.
constexpr std::array<std::string_view, 6> kPlacementKeys = {"type", "name", "position", "velocity", "start", "end"};

// Which placement keys an effect type takes.
enum class Placed {
  no,        // none: a "particles" effect says where each particle is
  window,    // position, velocity, start and end: the presets' emitters
  position,  // position and velocity only: cloth and jello, built with the scene
};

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

template <class Params>
Params parse_parameters(const JsonObject& o, std::span<const PresetParameter<Params>> table, Params params) {
  const std::vector<std::string_view> keys = parameter_keys(std::span<const std::string_view>(kPlacementKeys), table);
  o.allow_only(std::span<const std::string_view>(keys));
  read_parameters(o, table, params);
  return params;
}

template <EmitterPreset kPreset>
EffectKind parse_emitter_effect(const JsonObject& o) {
  return EmitterEffect{kPreset, parse_parameters(o, emitter_effect_parameters(), preset_defaults(kPreset))};
}

EffectKind parse_fireworks(const JsonObject& o) {
  return FireworksEffect{parse_parameters(o, fireworks_parameters(), FireworksParameters{})};
}

struct EffectType {
  EffectKind (*parse)(const JsonObject&);
  Placed placed;
};

constexpr std::array<NamedChoice<EffectType>, 7> kEffectTypes = {{
    {"particles", {[](const JsonObject& o) -> EffectKind { return parse_particles_effect(o); }, Placed::no}},
    {"smoke", {parse_emitter_effect<EmitterPreset::smoke>, Placed::window}},
    {"fire", {parse_emitter_effect<EmitterPreset::fire>, Placed::window}},
    {"snow", {parse_emitter_effect<EmitterPreset::snow>, Placed::window}},
    {"fireworks", {parse_fireworks, Placed::window}},
    {"cloth", {[](const JsonObject& o) -> EffectKind { return parse_cloth_effect(o); }, Placed::position}},
    {"jello", {[](const JsonObject& o) -> EffectKind { return parse_jello_effect(o); }, Placed::position}},
}};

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
  const EffectType& kind = choose(type, "effect type", kEffectTypes);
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
