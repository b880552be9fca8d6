#pragma once
// A preset's parameters as a table: each entry names one field of the preset's parameter
// struct, says what it means, reads an override of it from a scene, and writes its value
// back as JSON. One table serves parsing (with unknown keys rejected and the nearest name
// suggested), `plume effects` (every parameter with its default) and `plume check` (the
// values a scene ends up with).
//
//   constexpr std::array kParameters = {
//       parameter<&SnowParameters::rate, &JsonNode::non_negative_number>("rate", "flakes per second"), ...};
#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "effects/scene/json_reader.hpp"
#include "effects/scene/parameter_values.hpp"

namespace plume {

template <class Params>
struct PresetParameter {
  std::string_view name;
  std::string_view meaning;
  void (*read)(const JsonNode& node, Params& params);
  nlohmann::ordered_json (*show)(const Params& params);
};

namespace preset_parameter_detail {
template <class>
struct MemberOf;
template <class Owner, class Type>
struct MemberOf<Type Owner::*> {
  using owner = Owner;
  using type = Type;
};
}  // namespace preset_parameter_detail

// The parameter held in `kMember`, read by `kRead` (a JsonNode member function such as
// &JsonNode::positive_real, or a function of a JsonNode).
template <auto kMember, auto kRead>
constexpr auto parameter(std::string_view name, std::string_view meaning) {
  using Member = preset_parameter_detail::MemberOf<decltype(kMember)>;
  using Params = typename Member::owner;
  return PresetParameter<Params>{
      name, meaning,
      [](const JsonNode& node, Params& p) { p.*kMember = static_cast<typename Member::type>(std::invoke(kRead, node)); },
      [](const Params& p) { return to_json_value(p.*kMember); }};
}

// Reads every parameter the effect object `o` overrides into `params`.
template <class Params>
void read_parameters(const JsonObject& o, std::span<const PresetParameter<Params>> table, Params& params) {
  for (const PresetParameter<Params>& p : table) {
    if (const auto node = o.find(p.name)) p.read(*node, params);
  }
}

// The parameters' names, after `leading` (the keys every effect entry takes).
template <class Params>
std::vector<std::string_view> parameter_keys(std::span<const std::string_view> leading,
                                             std::span<const PresetParameter<Params>> table) {
  std::vector<std::string_view> keys(leading.begin(), leading.end());
  for (const PresetParameter<Params>& p : table) keys.push_back(p.name);
  return keys;
}

}  // namespace plume
