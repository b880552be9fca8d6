#include <plume/effect_rules.hpp>

#include "effects/presets/effect_types.hpp"

namespace plume {

EffectRules default_rules(std::string_view type) {
  EffectRules rules;
  rules.effect = type;
  if (const EffectType* known = find_effect_type(type)) rules.cull = known->cull;
  return rules;
}

}  // namespace plume
