#pragma once
// A string in a scene that picks one of a fixed set: a force type, an effect type, a
// layout. An unknown name fails with the nearest valid one suggested, or, when none is
// near, the valid ones listed:
//   /effects/0/type: unknown effect type "smok" (did you mean "smoke"?)
//   /effects/0/type: unknown effect type "rain" (valid: particles, smoke, fire, snow, fireworks, cloth, jello, fluid)
#include <string>
#include <string_view>
#include <vector>

#include "effects/scene/closest_match.hpp"
#include "effects/scene/json_reader.hpp"

namespace plume {

template <class T>
struct NamedChoice {
  std::string_view name;
  T value;
};

// "a, b, c" from a range of NamedChoice.
template <class Choices>
std::string choice_names(const Choices& choices) {
  std::string out;
  for (const auto& c : choices) {
    if (!out.empty()) out += ", ";
    out += c.name;
  }
  return out;
}

// The value named `name`, or null when none is.
template <class Choices>
const auto* find_choice(std::string_view name, const Choices& choices) {
  for (const auto& c : choices) {
    if (c.name == name) return &c.value;
  }
  return static_cast<decltype(&choices.begin()->value)>(nullptr);
}

// The value whose name is the string at `node`; `what` names the set in the message.
template <class Choices>
const auto& choose(const JsonNode& node, std::string_view what, const Choices& choices) {
  const std::string name = node.string();
  if (const auto* value = find_choice(name, choices)) return *value;
  // dump() quotes and escapes the name, so even control characters keep the message one line.
  const std::string unknown = "unknown " + std::string(what) + " " + node.value().dump();
  std::vector<std::string_view> names;
  for (const auto& c : choices) names.push_back(c.name);
  if (const auto suggestion = closest_match(name, names)) {
    node.fail(unknown + " (did you mean \"" + std::string(*suggestion) + "\"?)");
  }
  node.fail(unknown + " (valid: " + choice_names(choices) + ")");
}

}  // namespace plume
