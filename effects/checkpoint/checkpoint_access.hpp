#pragma once
// CheckpointAccess: the one way into the private state of an Effect and of the World behind
// its public face, to save it between steps and put it back. Restoring goes into a World
// built from the same scene (the checkpoint's fingerprint says so), so what the scene
// decides (blueprints, models, rules, capacities) is built anew and only what the steps
// changed travels:
//   World: steps, time, pending and dropped time, dropped events; per triggered effect its
//          name and trigger count (its instances' slots are built again on restore); per
//          slot its generation, use and culling, then its Effect.
//   Effect: stage, clock, emitter anchor and placement (moved or triggered emitters),
//          counters; per layer its random stream's seed, its emission clock (rate and the
//          fraction owed) and, while it holds one, its system: clock, pool (pool_state.hpp),
//          the implicit solver's warm start on springs, and its colliders' poses and the jumps
//          move_collider placed since the last step.
// Not kept: timings, the fault history, and what each step rebuilds before it reads it (force
// accumulators, neighbour and collider grids, fluid densities, the deaths a step records for
// its own bursts).
#include "effects/checkpoint/byte_stream.hpp"

namespace plume {

class Effect;
class WorldImpl;

struct CheckpointAccess {
  static void save(const Effect& effect, ByteWriter& out);
  static void restore(Effect& effect, ByteReader& in);
  static void save(const WorldImpl& world, ByteWriter& out);
  // Throws CheckpointError where the state is not one of this world's scene.
  static void restore(WorldImpl& world, ByteReader& in);
};

}  // namespace plume
