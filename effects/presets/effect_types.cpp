#include "effects/presets/effect_types.hpp"

#include <array>

#include "effects/presets/cloth_effect.hpp"
#include "effects/presets/emitter_effect.hpp"
#include "effects/presets/fireworks_preset.hpp"
#include "effects/presets/fluid_effect.hpp"
#include "effects/presets/jello_effect.hpp"
#include "effects/presets/particles_effect.hpp"
#include "effects/presets/preset_parameter.hpp"

namespace plume {
namespace {

// The keys every preset entry takes before its parameters.
constexpr std::array<std::string_view, 6> kPlacementKeys = {"type", "name", "position", "velocity", "start", "end"};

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

template <EmitterPreset kPreset>
std::vector<ParameterValue> emitter_defaults() {
  return parameter_values(EffectSpec{{}, {}, {}, EmitterEffect{kPreset, preset_defaults(kPreset)}});
}

template <class Kind>
std::vector<ParameterValue> defaults_of() {
  return parameter_values(EffectSpec{{}, {}, {}, Kind{}});
}

constexpr std::array<NamedChoice<EffectType>, 8> kEffectTypes = {{
    {"particles",
     {[](const JsonObject& o) -> EffectKind { return parse_particles_effect(o); }, Placed::no,
      "a fixed set of particles, given or generated (README: Scene files)", nullptr, CullPolicy::never}},
    {"smoke",
     {parse_emitter_effect<EmitterPreset::smoke>, Placed::window,
      "rises by buoyancy as it cools, curls in turbulence, grows and fades", emitter_defaults<EmitterPreset::smoke>,
      CullPolicy::pause}},
    {"fire",
     {parse_emitter_effect<EmitterPreset::fire>, Placed::window,
      "short-lived flames, white-yellow to red to dark, flickering, additive", emitter_defaults<EmitterPreset::fire>,
      CullPolicy::pause}},
    {"snow",
     {parse_emitter_effect<EmitterPreset::snow>, Placed::window,
      "slow flakes in gusty wind and turbulence that settle on the ground and stay",
      emitter_defaults<EmitterPreset::snow>, CullPolicy::pause}},
    {"fireworks",
     {parse_fireworks, Placed::window,
      "rockets that burst into shells of sparks falling under gravity and drag, fading", defaults_of<FireworksEffect>,
      CullPolicy::never}},
    {"cloth",
     {[](const JsonObject& o) -> EffectKind { return parse_cloth_effect(o); }, Placed::position,
      "a spring-mass cloth hanging from pinned particles: stretch, shear and bend springs", defaults_of<ClothEffect>,
      CullPolicy::never}},
    {"jello",
     {[](const JsonObject& o) -> EffectKind { return parse_jello_effect(o); }, Placed::position,
      "a spring-mass cube with structural, shear and bend springs", defaults_of<JelloEffect>, CullPolicy::never}},
    {"fluid",
     {[](const JsonObject& o) -> EffectKind { return parse_fluid_effect(o); }, Placed::no,
      "a block of liquid by SPH that splashes, settles and holds its volume (README: Fluids)", nullptr,
      CullPolicy::never}},
}};

}  // namespace

std::span<const NamedChoice<EffectType>> effect_types() { return kEffectTypes; }

const EffectType* find_effect_type(std::string_view name) {
  for (const NamedChoice<EffectType>& type : kEffectTypes) {
    if (type.name == name) return &type.value;
  }
  return nullptr;
}

std::string triggerable_types() {
  std::string names;
  for (const NamedChoice<EffectType>& type : kEffectTypes) {
    if (type.value.placed != Placed::window) continue;
    if (!names.empty()) names += ", ";
    names += type.name;
  }
  return names;
}

}  // namespace plume
