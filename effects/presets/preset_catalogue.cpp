#include "effects/presets/preset_catalogue.hpp"

namespace plume {
namespace {

template <class Params>
std::vector<ParameterValue> values(std::span<const PresetParameter<Params>> table, const Params& params) {
  std::vector<ParameterValue> out;
  for (const PresetParameter<Params>& p : table) out.push_back({p.name, p.meaning, p.show(params)});
  return out;
}

struct Values {
  std::vector<ParameterValue> operator()(const ParticlesEffect&) const { return {}; }
  std::vector<ParameterValue> operator()(const EmitterEffect& e) const {
    return values(emitter_effect_parameters(), e.parameters);
  }
  std::vector<ParameterValue> operator()(const FireworksEffect& e) const {
    return values(fireworks_parameters(), e.parameters);
  }
  std::vector<ParameterValue> operator()(const ClothEffect& e) const { return values(cloth_parameters(), e.parameters); }
  std::vector<ParameterValue> operator()(const JelloEffect& e) const { return values(jello_parameters(), e.parameters); }
};

}  // namespace

std::vector<PresetEntry> preset_catalogue() {
  return {
      {"smoke", "rises by buoyancy as it cools, curls in turbulence, grows and fades",
       values(emitter_effect_parameters(), preset_defaults(EmitterPreset::smoke))},
      {"fire", "short-lived flames, white-yellow to red to dark, flickering, additive",
       values(emitter_effect_parameters(), preset_defaults(EmitterPreset::fire))},
      {"snow", "slow flakes in gusty wind and turbulence that settle on the ground and stay",
       values(emitter_effect_parameters(), preset_defaults(EmitterPreset::snow))},
      {"fireworks", "rockets that burst into shells of sparks falling under gravity and drag, fading",
       values(fireworks_parameters(), FireworksParameters{})},
      {"cloth", "a spring-mass cloth hanging from pinned particles: stretch, shear and bend springs",
       values(cloth_parameters(), ClothParameters{})},
      {"jello", "a spring-mass cube with structural, shear and bend springs",
       values(jello_parameters(), JelloParameters{})},
  };
}

std::vector<ParameterValue> parameter_values(const EffectSpec& effect) {
  return std::visit(Values{}, effect.kind);
}

}  // namespace plume
