#pragma once

namespace plume {

// An arena reserves a slot per thread up front, so an absurd count would cost memory
// before any work; far beyond any core count Plume is run on.
inline constexpr int kMaxThreads = 1024;

// How a host runs a World.
struct WorldOptions {
  int threads = 0;  // worker threads, in [0, kMaxThreads]; 0 means all cores
};

}  // namespace plume
