#include "plume/effect_rules.hpp"

namespace plume {

EffectRules default_rules(std::string_view type) {
  EffectRules rules;
  rules.effect = type;
  const bool in_sync = type == "fireworks" || type == "particles" || type == "cloth" || type == "jello";
  rules.cull = in_sync ? CullPolicy::never : CullPolicy::pause;
  return rules;
}

}  // namespace plume
