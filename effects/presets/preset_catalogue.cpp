#include "effects/presets/preset_catalogue.hpp"

#include "effects/presets/effect_types.hpp"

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
  std::vector<ParameterValue> operator()(const FluidEffect&) const { return {}; }
};

}  // namespace

std::vector<PresetEntry> preset_catalogue() {
  std::vector<PresetEntry> catalogue;
  for (const NamedChoice<EffectType>& type : effect_types()) {
    if (type.value.defaults != nullptr) catalogue.push_back({type.name, type.value.summary, type.value.defaults()});
  }
  return catalogue;
}

std::vector<ParameterValue> parameter_values(const EffectSpec& effect) {
  return std::visit(Values{}, effect.kind);
}

}  // namespace plume
