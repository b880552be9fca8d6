#pragma once
// What happened in a World's steps, for the host to read after advance() or step(): the
// events of the last call, in the order they happened (effects in slot order within a step).
// They are kept in a buffer sized once (WorldOptions::max_events); events beyond it in one
// call are counted in World::events_dropped() rather than allocated for.
#include <cstdint>

#include <plume/effect_handle.hpp>
#include <plume/float3.hpp>

namespace plume {

struct WorldEvent {
  enum class Kind : std::uint8_t {
    effect_finished,   // the effect emitted its last and its last particle died; its handle is now stale
    burst,             // a particle burst into children at `position` (a firework shell); count: children
    pool_overflowed,   // count particles found its pools full and were not spawned
    budget_limited,    // count particles were not spawned because the World's budget was spent
    trigger_refused,   // every instance of the effect was busy; the trigger returned a null handle
    numerical_fault,   // the guard found count particles gone bad at `position`; World::faults() says more
  };
  Kind kind = Kind::effect_finished;
  EffectHandle effect;  // null for trigger_refused
  double time = 0.0;    // the World's time at the end of the step
  std::uint64_t count = 0;
  Float3 position{};  // burst: where; trigger_refused: where it was asked for
};

}  // namespace plume
