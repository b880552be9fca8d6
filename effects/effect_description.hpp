#pragma once
// One entry of a scene's "effects": its name and what kind of effect it is. Each kind is
// a description struct with a parser and a build_system() overload in its own file
// (particles_effect.hpp); adding a kind adds it to EffectKind and to the table of
// effect_description.cpp.
#include <cstddef>
#include <string>
#include <variant>

#include "effects/json_reader.hpp"
#include "effects/particles_effect.hpp"

namespace plume {

using EffectKind = std::variant<ParticlesEffect>;

struct EffectDescription {
  std::string name;  // unique in its scene: letters, digits, '_', '-', '.'
  EffectKind kind;
};

// Reads entry `index` of "effects". "type" is required; "name" defaults to
// "<type><index>", e.g. "particles0".
EffectDescription parse_effect(const JsonNode& node, std::size_t index);

}  // namespace plume
