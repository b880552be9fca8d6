#pragma once
// A string in a scene that picks one of a fixed set: a force type, an effect type, a
// layout. An unknown name fails with the valid ones listed:
//   /effects/0/type: unknown effect type "smok" (valid: particles)
#include <string>
#include <string_view>

#include "effects/json_reader.hpp"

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

// The value whose name is the string at `node`; `what` names the set in the message.
template <class Choices>
const auto& choose(const JsonNode& node, std::string_view what, const Choices& choices) {
  const std::string name = node.string();
  for (const auto& c : choices) {
    if (c.name == name) return c.value;
  }
  // dump() quotes and escapes the name, so even control characters keep the message one line.
  node.fail("unknown " + std::string(what) + " " + node.value().dump() + " (valid: " + choice_names(choices) + ")");
}

}  // namespace plume
