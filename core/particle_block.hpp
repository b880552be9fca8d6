#pragma once
// What a force kernel sees of a run of particles: the state it is evaluated at, their
// masses, and the accumulators it adds into. Plain arrays, so kernels stay stateless loops
// (the PositionBasedDynamics habit) that run unchanged on a chunk's scratch or a pool.
#include <cstddef>

namespace plume {

struct ParticleBlock {
  std::size_t n = 0;
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
  const float* vx = nullptr;
  const float* vy = nullptr;
  const float* vz = nullptr;
  const float* mass = nullptr;  // 0 for pinned particles, so fields move nothing there
  float* fx = nullptr;
  float* fy = nullptr;
  float* fz = nullptr;
};

}  // namespace plume
