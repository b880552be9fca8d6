#include "systems/particle_system.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>

#include "core/parallel.hpp"
#include "systems/particle_ode.hpp"

namespace plume {

// Working memory of one advance_range call, sized once and reused every step.
struct ParticleSystem::Scratch {
  ColumnState<float> current;
  AlignedBuffer<float> mass, fx, fy, fz;
  SolverWorkspace<ColumnState<float>> workspace;

  void reserve(std::size_t n) {
    current.resize(n);
    if (mass.capacity() < n) {
      for (auto* buffer : {&mass, &fx, &fy, &fz}) buffer->reset(n);
    }
  }
};

struct ParticleSystem::ChunkScratches {
  tbb::enumerable_thread_specific<Scratch> per_thread;
};

ParticleSystem::ParticleSystem(const PoolDescription& pool, ParticleModel model)
    : pool_(pool), model_(std::move(model)), chunk_scratch_(std::make_unique<ChunkScratches>()),
      pool_scratch_(std::make_unique<Scratch>()) {}

ParticleSystem::~ParticleSystem() = default;
ParticleSystem::ParticleSystem(ParticleSystem&&) noexcept = default;
ParticleSystem& ParticleSystem::operator=(ParticleSystem&&) noexcept = default;

template <class Executor>
void ParticleSystem::advance_range(Integrator method, double h, std::size_t begin, std::size_t end,
                                   Scratch& s) {
  const std::size_t n = end - begin;
  s.reserve(n);
  s.current.resize(n);
  const Attribute state_columns[6] = {Attribute::px, Attribute::py, Attribute::pz,
                                      Attribute::vx, Attribute::vy, Attribute::vz};
  const float* inverse_mass = pool_.column(Attribute::inverse_mass) + begin;

  // Load the state and the masses the fields scale by (0 for pinned particles).
  Executor::blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t c = 0; c < 6; ++c) {
      const float* src = pool_.column(state_columns[c]) + begin;
      std::copy(src + b, src + e, s.current.column(c) + b);
    }
    for (std::size_t i = b; i < e; ++i) s.mass[i] = inverse_mass[i] > 0.0f ? 1.0f / inverse_mass[i] : 0.0f;
  });

  ParticleOde<Executor> ode(model_, inverse_mass, s.current,
                            ForceScratch{s.mass.data(), {s.fx.data(), s.fy.data(), s.fz.data()}}, time_);
  plume::step(method, ode, h, s.workspace);

  // Collide against where the step began (still in the pool), then store.
  Executor::blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    const CollisionSpan span{e - b,
                             pool_.column(Attribute::px) + begin + b,
                             pool_.column(Attribute::py) + begin + b,
                             pool_.column(Attribute::pz) + begin + b,
                             pool_.column(Attribute::vx) + begin + b,
                             pool_.column(Attribute::vy) + begin + b,
                             pool_.column(Attribute::vz) + begin + b,
                             s.current.column(0) + b, s.current.column(1) + b, s.current.column(2) + b,
                             s.current.column(3) + b, s.current.column(4) + b, s.current.column(5) + b};
    for (const Plane& plane : model_.planes) collide(plane, span);
    for (std::size_t c = 0; c < 6; ++c) {
      const float* src = s.current.column(c);
      std::copy(src + b, src + e, pool_.column(state_columns[c]) + begin + b);
    }
  });
}

void ParticleSystem::step(Integrator method, double h) {
  const std::size_t n = pool_.alive();
  if (model_.springs.empty()) {
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    // One chunk per task: a chunk's whole step is tens of microseconds of work.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      Scratch& scratch = chunk_scratch_->per_thread.local();
      for (std::size_t c = r.begin(); c != r.end(); ++c) {
        advance_range<SerialExecutor>(method, h, c * kChunk, std::min(n, (c + 1) * kChunk), scratch);
      }
    });
  } else {
    advance_range<ParallelExecutor>(method, h, 0, n, *pool_scratch_);
  }
  time_ += h;
}

}  // namespace plume
