#pragma once

namespace plume {

// An arena reserves a slot per thread up front, so an absurd count would cost memory
// before any work; far beyond any core count Plume is run on.
inline constexpr int kMaxThreads = 1024;

// How a host runs a World.
struct WorldOptions {
  int threads = 0;  // worker threads, in [0, kMaxThreads]; 0 means all cores
  // advance() takes at most this many fixed steps per call (>= 1): after a long stall the
  // world drops the time beyond them (counted) rather than spiral into ever longer frames.
  int max_steps_per_advance = 8;
  bool measure_phases = false;  // time each phase of every effect (a few clock reads per chunk)
};

}  // namespace plume
