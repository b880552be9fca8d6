#include "systems/particle_system.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <vector>

#include "core/parallel.hpp"
#include "systems/particle_ode.hpp"

namespace plume {

// Working memory of one advance_range call, sized once and reused every step.
struct ParticleSystem::Scratch {
  AlignedBuffer<float> mass, fx, fy, fz;
  std::vector<AlignedBuffer<std::uint32_t>> contact;  // one column per plane
  SolverWorkspace<ColumnState<float>> workspace;

  void reserve(std::size_t n, std::size_t planes) {
    if (mass.capacity() < n) {
      for (auto* buffer : {&mass, &fx, &fy, &fz}) buffer->reset(n);
      contact.clear();
    }
    while (contact.size() < planes) contact.emplace_back(mass.capacity());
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
  const std::size_t planes = model_.planes.size();
  s.reserve(n, planes);
  const ParticleSpan particles = ParticleSpan{pool_.alive(),
                                              pool_.column(Attribute::px), pool_.column(Attribute::py),
                                              pool_.column(Attribute::pz), pool_.column(Attribute::vx),
                                              pool_.column(Attribute::vy), pool_.column(Attribute::vz)}
                                     .subspan(begin, n);
  const float* inverse_mass = pool_.column(Attribute::inverse_mass) + begin;

  // Before the step: the masses the fields scale by (0 for pinned particles), and where each
  // particle stands against each plane.
  Executor::blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) s.mass[i] = inverse_mass[i] > 0.0f ? 1.0f / inverse_mass[i] : 0.0f;
    for (std::size_t p = 0; p < planes; ++p) {
      classify_contacts(model_.planes[p], particles.subspan(b, e - b), s.contact[p].data() + b);
    }
  });

  ParticleOde<Executor> ode(model_, particles, inverse_mass,
                            ForceScratch{s.mass.data(), {s.fx.data(), s.fy.data(), s.fz.data()}}, time_);
  plume::step(method, ode, h, s.workspace);

  // After the step: the lecture's post-step collision projection.
  if (planes != 0) {
    Executor::blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t p = 0; p < planes; ++p) {
        collide(model_.planes[p], s.contact[p].data() + b, particles.subspan(b, e - b));
      }
    });
  }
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
