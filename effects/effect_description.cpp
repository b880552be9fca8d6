#include "effects/effect_description.hpp"

#include <algorithm>
#include <array>

#include "effects/named_choice.hpp"

namespace plume {
namespace {

using EffectParser = EffectKind (*)(const JsonObject&);

constexpr std::array<NamedChoice<EffectParser>, 1> kEffectTypes = {{
    {"particles", [](const JsonObject& o) -> EffectKind { return parse_particles_effect(o); }},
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

EffectDescription parse_effect(const JsonNode& node, std::size_t index) {
  const JsonObject o = node.object();
  const JsonNode type = o.at("type");
  const EffectParser parse = choose(type, "effect type", kEffectTypes);
  EffectDescription effect{type.string() + std::to_string(index), parse(o)};
  if (const auto name = o.find("name")) {
    effect.name = name->string();
    if (!is_plain_name(effect.name)) {
      name->fail("expected a name of letters, digits, '_', '-' and '.', got " + name->value().dump());
    }
  }
  return effect;
}

}  // namespace plume
