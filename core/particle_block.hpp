#pragma once
// What a force kernel sees of a run of particles: the state it is evaluated at, their
// masses, and the accumulators it adds into. Plain arrays, so kernels stay stateless loops
// (the PositionBasedDynamics habit) that run unchanged on a chunk's scratch or a pool.
// The columns never overlap; restrict says so, and lets every kernel vectorise without
// run-time alias checks (a kernel reading six columns and writing three would need more
// checks than the compiler will emit).
#include <cstddef>

namespace plume {

struct ParticleBlock {
  std::size_t n = 0;
  const float* __restrict x = nullptr;
  const float* __restrict y = nullptr;
  const float* __restrict z = nullptr;
  const float* __restrict vx = nullptr;
  const float* __restrict vy = nullptr;
  const float* __restrict vz = nullptr;
  const float* __restrict mass = nullptr;  // 0 for pinned particles, so fields move nothing there
  float* __restrict fx = nullptr;
  float* __restrict fy = nullptr;
  float* __restrict fz = nullptr;
  // Seconds each particle has lived, for fields that change with age; null when the pool
  // keeps no ages.
  const float* __restrict age = nullptr;
};

}  // namespace plume
