#pragma once
// W1 rain as the Odeint peers hold it: one flat std::vector<float> with every particle's
// (x, y, z, vx, vy, vz) interleaved, and the per-particle pieces of its step, shared by the
// serial peers (w1_peers_bench.cpp) and the OpenMP one (w1_odeint_omp_bench.cpp) so that
// both step exactly the W1 block of W1/<integrator>/N.
#include <cstddef>
#include <vector>

#include "core/particle_pool.hpp"
#include "emitters/rain_block.hpp"

namespace plume::bench {

constexpr double kRainStep = 1.0 / 240.0;
constexpr float kRainGravity = -9.81f;
constexpr float kRainDrag = 0.1f;
constexpr float kRainRestitution = 0.5f;
constexpr float kRainContactEpsilon = 1e-3f;

// The W1 block's initial state, particle by particle, as (x, y, z, vx, vy, vz).
inline std::vector<float> interleaved_rain_state(std::size_t n) {
  ParticlePool pool({n, {}});
  spawn_rain_block(pool, n);
  std::vector<float> state(6 * n);
  for (std::size_t c = 0; c < kStateAttributes.size(); ++c) {
    const float* column = pool.column(kStateAttributes[c]);
    for (std::size_t i = 0; i < n; ++i) state[6 * i + c] = column[i];
  }
  return state;
}

// dx/dt = v, dv/dt = g - k v for a unit mass: one particle's six values `p` to `d`.
inline void rain_derivative(const float* p, float* d) {
  d[0] = p[3];
  d[1] = p[4];
  d[2] = p[5];
  d[3] = -kRainDrag * p[3];
  d[4] = kRainGravity - kRainDrag * p[4];
  d[5] = -kRainDrag * p[5];
}

// The ground plane y = 0 after a step: a particle near or behind it and heading in bounces
// with restitution 0.5 (or stops if it was already resting) and is put back on the plane.
inline void rain_ground_contact(float& py, float& vy, float y_before) {
  if (py < kRainContactEpsilon && vy < 0.0f) {
    vy = y_before < kRainContactEpsilon ? 0.0f : -kRainRestitution * vy;
    if (py < 0.0f) py = 0.0f;
  }
}

}  // namespace plume::bench
