#pragma once
// What a host can read of one effect in a World: where it is in its life, its particles,
// what it dropped, and where its step's time went. Read with World::stats(handle), or for
// every slot with World::slot_stats(i).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <plume/effect_handle.hpp>
#include <plume/float3.hpp>

namespace plume {

enum class EffectStage {
  waiting,   // before its start time: nothing allocated
  running,   // emitting, or its particles still alive
  finished,  // emitted its last and its last particle died (or was stopped)
};

// Seconds spent in each phase of the effect's steps, over its whole run. The phases inside
// the chunked parallel pass are summed over threads; emit and compact are wall time. Zero
// unless WorldOptions::measure_phases.
struct PhaseTimings {
  double emit = 0.0;       // spawning from the emitters and death bursts
  double forces = 0.0;     // accumulating force fields and springs
  double integrate = 0.0;  // the solver's own arithmetic, around the force evaluations
  double collide = 0.0;    // classifying contacts and projecting out of colliders
  double age = 0.0;        // ageing, kill marks and attributes over life
  double compact = 0.0;    // recording deaths and removing the dead
};

struct EffectStats {
  EffectHandle handle;     // null for an idle instance slot
  std::string_view name;   // "chimney"; valid while the World lives
  std::string_view type;   // "smoke"
  EffectStage stage = EffectStage::waiting;
  double time = 0.0;       // s: the effect's own clock (a paused effect's stops)
  Float3 emitter{};        // where its emitter is now
  std::size_t layers = 0;  // pools: 1, or 2 for fireworks (rockets, sparks); +1 for on_collision children
  std::size_t alive = 0;   // live particles over its layers
  std::size_t peak_alive = 0;
  std::size_t capacity = 0;  // particles its allocated pools hold at most
  std::size_t bytes = 0;     // memory its allocated pools hold
  std::uint64_t spawned = 0;
  std::uint64_t overflowed = 0;      // spawns dropped because a pool was full
  std::uint64_t budget_limited = 0;  // spawns left out because the World's budget was spent
  std::uint64_t particle_steps = 0;  // particles stepped, summed over steps and layers
  PhaseTimings timings;
};

// Physical readings of an effect, for diagnostics and stability studies: computed when asked,
// over every live particle.
struct EffectEnergy {
  bool finite = true;               // every position and velocity a finite number
  bool has_springs = false;         // a spring-mass effect (cloth, jello)
  double max_spring_stretch = 0.0;  // largest length / rest length over its springs (1: at rest)
  double kinetic = 0.0;             // J: sum of m v^2 / 2 over free particles
  double gravity = 0.0;             // J: sum of -m g . x for every gravity field
  double springs = 0.0;             // J: sum of k_s (|l| - r)^2 / 2
  [[nodiscard]] double total() const noexcept { return kinetic + gravity + springs; }
};

}  // namespace plume
