#include "effects/world/fault_policy.hpp"

#include <cstdio>

#include "effects/scene/float3_conversion.hpp"

namespace plume {

std::string describe(const NumericalFault& f) {
  const ParticleFault& p = f.particle;
  char state[256];
  std::snprintf(state, sizeof state, "at (%g, %g, %g) m moving (%g, %g, %g) m/s", p.position.x, p.position.y,
                p.position.z, p.velocity.x, p.velocity.y, p.velocity.z);
  char when[96];
  std::snprintf(when, sizeof when, " at step %llu (t = %g s): ", static_cast<unsigned long long>(f.step), f.time);
  const std::string what = finite(p.position) && finite(p.velocity) ? "ran away" : "is not a finite number";
  const std::string outcome = f.action == FaultAction::stop
                                  ? "; the effect was stopped"
                                  : "; " + std::to_string(f.removed) + " such particles were removed";
  return "effect \"" + f.effect_name + "\" (" + f.effect_type + ") blew up" + when + "particle " +
         std::to_string(p.serial) + " of layer \"" + f.layer + "\" " + what + ", " + state + outcome + ". Likely cause: " +
         f.cause;
}

}  // namespace plume
