#pragma once
// What a World does when its numerical guard (systems/numerical_guard.hpp) finds a particle
// whose state is not finite or has run away, chosen by a scene's "guard":
//   "guard": {"on_fault": "remove", "max_position": 1e5, "max_speed": 1e4}
#include <cstddef>
#include <cstdint>
#include <string>

#include "plume/effect_handle.hpp"
#include "systems/numerical_guard.hpp"

namespace plume {

enum class FaultAction {
  stop,    // the effect stops at once and its particles go; `plume` fails with status 3
  remove,  // the bad particles are removed and the effect goes on
};

struct FaultPolicy {
  FaultAction on_fault = FaultAction::stop;
  GuardLimits limits;
};

// One fault the guard found: which effect, which particle, when, and the likely cause.
struct NumericalFault {
  EffectHandle effect;
  std::string effect_name;
  std::string effect_type;
  std::string layer;
  std::uint64_t step = 0;  // the World's steps_taken() after the step that made it
  double time = 0.0;       // s, the World's time then
  ParticleFault particle;  // the lowest-index bad particle
  std::size_t removed = 0;  // particles removed (FaultAction::remove) or lost with the effect (stop)
  FaultAction action = FaultAction::stop;
  std::string cause;  // fault_cause()
};

// "effect "banner" (cloth) blew up at step 3 (t = 0.05 s): particle 17 of 1024 ... : <cause>"
std::string describe(const NumericalFault& fault);

}  // namespace plume
