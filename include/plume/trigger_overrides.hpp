#pragma once
// What a trigger may change of the effect it starts, beside where it starts.
#include <optional>

#include <plume/float3.hpp>

namespace plume {

struct TriggerOverrides {
  Float3 velocity{};  // m/s: the emitter moves on at this until World::move
  // Seconds it emits, > 0 (infinity: until stopped); default the template's end - start,
  // which for a preset is forever.
  std::optional<double> duration{};
  // Times the emitters' rates, finite and >= 0. The pools are sized for 1: beyond it they
  // may overflow (counted, and reported as an event).
  double rate_scale = 1.0;
};

}  // namespace plume
