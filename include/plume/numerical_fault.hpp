#pragma once
// What a World's numerical guard reports: after each step, a scan of every effect's
// particles for a state that is no longer finite or has run away (beyond the scene's
// "guard" limits), with the particle, the step and the likely cause.
//   "guard": {"on_fault": "remove", "max_position": 1e5, "max_speed": 1e4}
#include <cstddef>
#include <cstdint>
#include <string>

#include <plume/effect_handle.hpp>
#include <plume/float3.hpp>

namespace plume {

enum class FaultAction {
  stop,    // the effect stops at once and its particles go; `plume` fails with status 3
  remove,  // the bad particles are removed and the effect goes on
};

// The lowest-index bad particle of a layer when the guard found it.
struct ParticleFault {
  std::size_t index = 0;  // in the layer's live particles
  std::uint64_t serial = 0;
  Float3 position{};
  Float3 velocity{};
};

// One fault the guard found: which effect, which particle, when, and the likely cause.
struct NumericalFault {
  EffectHandle effect;
  std::string effect_name;
  std::string effect_type;
  std::string layer;
  std::uint64_t step = 0;  // the World's steps_taken() after the step that made it
  double time = 0.0;       // s, the World's time then
  ParticleFault particle;
  std::size_t removed = 0;  // particles removed (FaultAction::remove) or lost with the effect (stop)
  FaultAction action = FaultAction::stop;
  std::string cause;  // e.g. the explicit step limit h < 2/w of the stiffest spring
};

// "effect "banner" (cloth) blew up at step 3 (t = 0.05 s): particle 17 of 1024 ... : <cause>"
std::string describe(const NumericalFault& fault);

}  // namespace plume
