#pragma once
// ParticleSystem: a pool of particles, what acts on them, and their clock.
//
// step() advances every live particle by h with a chosen integrator and then projects them
// out of the planes. Two paths, one solver code:
//   - Without springs every particle's motion is its own small ODE, so the pool is cut into
//     fixed chunks of kChunk particles and each task runs the whole step on one chunk in
//     cache: load, integrate (all stages, all three derivative phases), collide, store. The
//     pool streams through memory once per step.
//   - With springs the particles are coupled, so the step runs over the whole pool, each
//     derivative phase a parallel loop with a barrier after it.
// Chunk boundaries are fixed multiples of kChunk and nothing is reduced across particles,
// so the result is bit-identical for any number of threads.
#include <cstddef>
#include <memory>

#include "core/integrator.hpp"
#include "core/particle_pool.hpp"
#include "systems/particle_model.hpp"

namespace plume {

// 1024 particles: a 24 KiB state, and RK4's five work states and the force scratch put a
// chunk's working set near 170 KiB, inside a typical L2.
inline constexpr std::size_t kChunk = 1024;

class ParticleSystem {
 public:
  ParticleSystem(const PoolDescription& pool, ParticleModel model);
  ~ParticleSystem();
  ParticleSystem(ParticleSystem&&) noexcept;
  ParticleSystem& operator=(ParticleSystem&&) noexcept;

  [[nodiscard]] ParticlePool& pool() noexcept { return pool_; }
  [[nodiscard]] const ParticlePool& pool() const noexcept { return pool_; }
  [[nodiscard]] const ParticleModel& model() const noexcept { return model_; }
  [[nodiscard]] double time() const noexcept { return time_; }

  // Advances the live particles by h seconds. Runs in the caller's task arena.
  void step(Integrator method, double h);

 private:
  struct Scratch;
  struct ChunkScratches;

  template <class Executor>
  void advance_range(Integrator method, double h, std::size_t begin, std::size_t end, Scratch& scratch);

  ParticlePool pool_;
  ParticleModel model_;
  double time_ = 0.0;
  std::unique_ptr<ChunkScratches> chunk_scratch_;  // one per worker thread
  std::unique_ptr<Scratch> pool_scratch_;          // the coupled path's, pool-wide
};

}  // namespace plume
