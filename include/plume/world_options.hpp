#pragma once
// How a host runs a World. Every field has a default; name only what differs:
//   plume::World world(scene, {.threads = 2, .particle_budget = 200'000});
#include <cstddef>
#include <cstdint>
#include <vector>

#include <plume/effect_rules.hpp>
#include <plume/task_arena.hpp>

namespace plume {

// An arena reserves a slot per thread up front, so an absurd count would cost memory
// before any work; far beyond any core count Plume is run on.
inline constexpr int kMaxThreads = 1024;

struct WorldOptions {
  int threads = 0;  // worker threads, in [0, kMaxThreads]; 0 means all cores (or the host's arena)
  // The host's arena to run every step in, instead of one of the World's own; it must
  // outlive the World. With it, threads must be 0.
  tbb::task_arena* arena = nullptr;
  // advance() takes at most this many fixed steps per call (>= 1): after a long stall the
  // world drops the time beyond them (counted) rather than spiral into ever longer frames.
  int max_steps_per_advance = 8;
  // Live particles all effects together may grow to by spawning (0: no budget). Spawns
  // beyond it are left out, in slot order, and reported as budget_limited events.
  std::uint64_t particle_budget = 0;
  // Rules for effects by name or type; an effect named in none gets default_rules(type).
  std::vector<EffectRules> rules{};
  // A culled effect with CullPolicy::lower_rate steps once every this many steps (>= 2).
  int culled_step_ratio = 4;
  std::size_t max_events = 1024;  // events kept per step() or advance() (>= 1)
  bool measure_phases = false;  // time each phase of every effect (a few clock reads per chunk)
};

}  // namespace plume
