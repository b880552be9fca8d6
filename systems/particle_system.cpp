#include "systems/particle_system.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/colliders/plane_impacts.hpp"
#include "core/parallel.hpp"
#include "systems/contact_log.hpp"
#include "systems/particle_euler.hpp"
#include "systems/particle_implicit_euler.hpp"
#include "systems/particle_ode.hpp"
#include "systems/particle_rest.hpp"
#include "systems/particle_rk4.hpp"
#include "systems/phase_timer.hpp"
#include "systems/fluid/sph_fluid.hpp"
#include "systems/interaction_step.hpp"
#include "systems/spring_implicit_euler.hpp"
#include "systems/velocity_damping.hpp"

namespace plume {
namespace {

// A chunk is stepped a tile at a time, so that what one pass of the step leaves for the next
// (state, inverse mass, mass, contacts, forces: 13 KiB for Euler) stays in L1 between passes.
constexpr std::size_t kTile = 256;

// The planes a tile may rest on: the first few of a model's (an effect's ground and a scene's).
constexpr std::size_t kMostRestPlanes = 8;

void check_look(const AttributesOverLife& look, const ParticlePool& pool) {
  if (look.flicker.amount > 0.0f && look.alpha.empty()) {
    throw std::invalid_argument("flicker scales an alpha curve: give the look one");
  }
  const bool ages = pool.has(Attribute::age);
  if (look.needs_colour() && !(ages && pool.has(Attribute::red))) {
    throw std::invalid_argument("a colour ramp, alpha curve or flicker needs a pool with life and colour columns");
  }
  if (look.needs_size() && !(ages && pool.has(Attribute::size))) {
    throw std::invalid_argument("a size curve needs a pool with life and size columns");
  }
}

// The life and look columns of particles [first, first + count); null where the pool has none.
LifeColumns life_columns(ParticlePool& pool, std::size_t first, std::size_t count) {
  const auto column = [&](Attribute a) { return pool.has(a) ? pool.column(a) + first : nullptr; };
  return {count,
          column(Attribute::age),
          column(Attribute::lifetime),
          pool.marks() + first,
          pool.serial() + first,
          column(Attribute::red),
          column(Attribute::green),
          column(Attribute::blue),
          column(Attribute::alpha),
          column(Attribute::size)};
}

}  // namespace

// Working memory of one advance_range call, sized once and reused every step.
struct ParticleSystem::Scratch {
  AlignedBuffer<float> mass, fx, fy, fz, normalised_age;
  // The state before the step: positions for static friction, and with colliders the
  // whole of it, for their step segments.
  AlignedBuffer<float> start_x, start_y, start_z, start_vx, start_vy, start_vz;
  std::vector<AlignedBuffer<std::uint32_t>> contact;  // one column per plane
  // A tile's awake particles when some rest (systems/particle_rest.hpp): their indices, and
  // their state packed.
  AlignedBuffer<std::uint32_t> awake;
  AlignedBuffer<std::uint8_t> awake_dying;
  AlignedBuffer<float> awake_x, awake_y, awake_z, awake_vx, awake_vy, awake_vz, awake_inverse_mass, awake_age;
  SolverWorkspace<ColumnState<float>> workspace;
  StepTimings timings;  // this thread's share of the step's phases
  std::uint64_t rested = 0;  // this thread's particles that rested this step
  bool beyond_guard = false;  // whether a tile of this thread's had a particle beyond the guard's limits

  // At least a whole chunk: the first chunk a scratch meets may be a short one (a pool's
  // last, or a young pool), and growing later would allocate in the middle of a run.
  void reserve(std::size_t n, std::size_t planes) {
    if (mass.capacity() < n) {
      const std::size_t size = std::max(n, kChunk);
      for (auto* buffer : {&mass, &fx, &fy, &fz, &normalised_age, &start_x, &start_y, &start_z, &start_vx, &start_vy,
                           &start_vz, &awake_x, &awake_y, &awake_z, &awake_vx, &awake_vy, &awake_vz,
                           &awake_inverse_mass, &awake_age}) {
        buffer->reset(size);
      }
      awake.reset(size);
      awake_dying.reset(size);
      contact.clear();
    }
    while (contact.size() < planes) contact.emplace_back(mass.capacity());
  }
};

struct ParticleSystem::ChunkScratches {
  tbb::enumerable_thread_specific<Scratch> per_thread;
};

ParticleSystem::ParticleSystem(const PoolDescription& pool, ParticleModel model, double start_time)
    : pool_(pool), model_(std::move(model)), time_(start_time), chunk_scratch_(std::make_unique<ChunkScratches>()),
      pool_scratch_(std::make_unique<Scratch>()) {
  check_look(model_.look, pool_);
  if (!model_.interactions.empty()) interactions_ = std::make_unique<InteractionStep>(pool_.capacity(), model_.springs.empty());
  if (model_.fluid) fluid_ = std::make_unique<SphFluid>(*model_.fluid, model_.planes, pool_.capacity());
}

ParticleSystem::~ParticleSystem() = default;
ParticleSystem::ParticleSystem(ParticleSystem&&) noexcept = default;
ParticleSystem& ParticleSystem::operator=(ParticleSystem&&) noexcept = default;

int ParticleSystem::last_solver_iterations() const noexcept { return implicit_ ? implicit_->last_iterations() : 0; }

void ParticleSystem::restore_clock(double time, std::uint64_t particle_steps, std::uint64_t steps) noexcept {
  time_ = time;
  particle_steps_ = particle_steps;
  steps_ = steps;
  guarded_ = 0;  // the pool was set by other means
}

std::span<const double> ParticleSystem::implicit_warm_start() const noexcept {
  return implicit_ ? implicit_->warm_start() : std::span<const double>{};
}

bool ParticleSystem::restore_implicit_warm_start(std::span<const double> dv) {
  if (dv.empty()) return true;
  if (model_.springs.empty()) return false;
  if (!implicit_) implicit_ = std::make_unique<SpringImplicitEuler>();
  return implicit_->restore_warm_start(model_.springs, pool_.column(Attribute::inverse_mass), pool_.alive(), dv);
}

void ParticleSystem::restart(double t) noexcept {
  pool_.clear();
  deaths_.clear();
  if (contacts_) contacts_->clear();
  spring_history_.clear();
  guarded_ = 0;
  time_ = t;
}

void ParticleSystem::keep_contacts(std::size_t budget, ContactReaction reaction) {
  contacts_ = std::make_unique<ContactLog>(budget, reaction);
}

std::span<const ContactEvent> ParticleSystem::contacts() const noexcept {
  return contacts_ ? contacts_->events() : std::span<const ContactEvent>{};
}

std::uint64_t ParticleSystem::contacts_dropped() const noexcept { return contacts_ ? contacts_->dropped() : 0; }

void ParticleSystem::keep_deaths(bool keep) {
  keep_deaths_ = keep;
  deaths_.clear();
  if (keep) deaths_.reserve(pool_.capacity());
}

// A run of particles: its first index in the pool, its state, its inverse masses, its ages
// (null for a pool without) and its marks to die (a byte each).
struct ParticleSystem::Run {
  std::size_t begin;
  ParticleSpan particles;
  const float* inverse_mass;
  const float* age;
  std::uint8_t* dying;
};

template <class Executor>
void ParticleSystem::advance_range(Integrator method, double h, StepLook look, std::size_t begin, std::size_t end,
                                   Scratch& s) {
  const std::size_t n = end - begin;
  s.reserve(n, model_.planes.size());
  const Run run{begin,
                ParticleSpan{pool_.alive(),
                             pool_.column(Attribute::px), pool_.column(Attribute::py),
                             pool_.column(Attribute::pz), pool_.column(Attribute::vx),
                             pool_.column(Attribute::vy), pool_.column(Attribute::vz)}
                    .subspan(begin, n),
                pool_.column(Attribute::inverse_mass) + begin,
                pool_.has(Attribute::age) ? pool_.column(Attribute::age) + begin : nullptr,
                pool_.marks() + begin};
  // Classifying contacts counts as collision work, as the projection after the step does.
  timed(sink(s.timings.collide), [&] { classify<Executor>(run, s); });
  const std::size_t awake = may_rest(method, run) ? list_awake(run, s) : run.particles.n;
  // A tile where fewer than a quarter of the particles rest is stepped in full: gathering the
  // awake ones into a packed run and putting them back would cost more than resting saves.
  if (4 * awake > 3 * run.particles.n) {
    integrate<Executor>(method, h, run, s);
    timed(sink(s.timings.collide), [&] { collide<Executor>(run, s); });
  } else {
    s.rested += run.particles.n - awake;
    if (awake > 0) step_awake(method, h, run, awake, s);
  }
  timed(sink(s.timings.age), [&] { age<Executor>(h, look, run, s); });
  if (guard_ && any_beyond(run.particles, *guard_)) s.beyond_guard = true;
}

// Particles at rest on a rough plane or collider keep their state between their tile's checks
// (systems/particle_rest.hpp): only under the Euler methods, tiles of the chunked path, with
// no container, and without kept contacts (recorded by pool index, which a packed run of
// the awake ones does not keep).
bool ParticleSystem::may_rest(Integrator method, const Run& run) const noexcept {
  const std::uint32_t every = model_.rest_check_every;
  if (every == 0 || !model_.springs.empty() || model_.colliders.reaches_everywhere() || contacts_) return false;
  if (method != Integrator::euler && method != Integrator::symplectic_euler) return false;
  return !rest_checked(steps_, run.begin, kTile, every);
}

std::size_t ParticleSystem::list_awake(const Run& run, Scratch& s) const noexcept {
  const std::uint32_t* contact[kMostRestPlanes];
  const std::size_t planes = std::min(model_.planes.size(), kMostRestPlanes);
  for (std::size_t p = 0; p < planes; ++p) contact[p] = s.contact[p].data();
  const ColliderSet* colliders = model_.colliders.empty() ? nullptr : &model_.colliders;
  HoldMemo* memo = hold_memo_.size() >= run.begin + run.particles.n ? hold_memo_.data() + run.begin : nullptr;
  return plume::list_awake(run.particles, std::span(model_.planes).first(planes), std::span(contact, planes), colliders,
                           memo, s.awake.data());
}

// The awake particles of a tile, packed: their state into the scratch's own columns, what
// classify left for them moved to the front of its buffers (in place: the list only ever
// reads at or after where it writes), stepped as a run of their own, and put back.
void ParticleSystem::step_awake(Integrator method, double h, const Run& run, std::size_t awake, Scratch& s) {
  const std::uint32_t* index = s.awake.data();
  const ParticleSpan& from = run.particles;
  const std::size_t planes = model_.planes.size();
  const bool colliders = !model_.colliders.empty();
  // The state columns, the pool's beside the packed run's: gathered here, put back after.
  float* const pool_state[] = {from.x, from.y, from.z, from.vx, from.vy, from.vz};
  float* const packed_state[] = {s.awake_x.data(),  s.awake_y.data(),  s.awake_z.data(),
                                 s.awake_vx.data(), s.awake_vy.data(), s.awake_vz.data()};
  for (std::size_t k = 0; k < awake; ++k) {
    const std::uint32_t i = index[k];
    for (std::size_t c = 0; c < 6; ++c) packed_state[c][k] = pool_state[c][i];
    s.awake_inverse_mass[k] = run.inverse_mass[i];
    if (run.age != nullptr) s.awake_age[k] = run.age[i];
    s.awake_dying[k] = run.dying[i];
    s.mass[k] = s.mass[i];
    s.start_x[k] = s.start_x[i];
    s.start_y[k] = s.start_y[i];
    s.start_z[k] = s.start_z[i];
    if (colliders) {
      s.start_vx[k] = s.start_vx[i];
      s.start_vy[k] = s.start_vy[i];
      s.start_vz[k] = s.start_vz[i];
    }
    for (std::size_t p = 0; p < planes; ++p) s.contact[p][k] = s.contact[p][i];
  }
  const Run packed{run.begin,
                   {awake, packed_state[0], packed_state[1], packed_state[2], packed_state[3], packed_state[4],
                    packed_state[5]},
                   s.awake_inverse_mass.data(),
                   run.age != nullptr ? s.awake_age.data() : nullptr,
                   s.awake_dying.data()};
  integrate<SerialExecutor>(method, h, packed, s);
  timed(sink(s.timings.collide), [&] { collide<SerialExecutor>(packed, s); });
  for (std::size_t k = 0; k < awake; ++k) {
    const std::uint32_t i = index[k];
    for (std::size_t c = 0; c < 6; ++c) pool_state[c][i] = packed_state[c][k];
    run.dying[i] = s.awake_dying[k];  // a drain's kills
  }
}

// Before the step: the masses the fields scale by (0 for pinned particles), and where each
// particle stands against each plane.
template <class Executor>
void ParticleSystem::classify(const Run& run, Scratch& s) {
  const ParticleSpan& particles = run.particles;
  const std::size_t planes = model_.planes.size();
  // Rough planes hold resting particles where the step began (static friction); colliders
  // test the segment from there.
  const bool colliders = !model_.colliders.empty();
  const bool hold = colliders || std::any_of(model_.planes.begin(), model_.planes.end(),
                                             [](const Plane& p) { return p.friction > 0.0f; });
  Executor::blocks(particles.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) s.mass[i] = run.inverse_mass[i] > 0.0f ? 1.0f / run.inverse_mass[i] : 0.0f;
    for (std::size_t p = 0; p < planes; ++p) {
      classify_contacts(model_.planes[p], particles.subspan(b, e - b), s.contact[p].data() + b);
    }
    if (hold) {
      std::copy(particles.x + b, particles.x + e, s.start_x.data() + b);
      std::copy(particles.y + b, particles.y + e, s.start_y.data() + b);
      std::copy(particles.z + b, particles.z + e, s.start_z.data() + b);
    }
    if (colliders) {
      std::copy(particles.vx + b, particles.vx + e, s.start_vx.data() + b);
      std::copy(particles.vy + b, particles.vy + e, s.start_vy.data() + b);
      std::copy(particles.vz + b, particles.vz + e, s.start_vz.data() + b);
    }
  });
}

// The step itself. integrate counts the solver's own arithmetic: the force evaluations time
// themselves into forces, so their share comes off integrate's.
template <class Executor>
void ParticleSystem::integrate(Integrator method, double h, const Run& run, Scratch& s) {
  double* const seconds = sink(s.timings.integrate);
  const bool implicit = method == Integrator::implicit_euler || method == Integrator::bdf2;
  if (implicit && !model_.springs.empty()) {
    // Springs are only stepped pool-wide, so here the run is the whole pool. The solver times
    // its own phases (assemble, solve, apply), all of them solver arithmetic.
    if (!implicit_) implicit_ = std::make_unique<SpringImplicitEuler>();
    if (method == Integrator::bdf2) {
      implicit_->step_bdf2(model_, run.particles, run.inverse_mass, s.mass.data(), time_, steps_, h, spring_history_,
                           seconds);
    } else {
      implicit_->step(model_, run.particles, run.inverse_mass, s.mass.data(), time_, steps_, h, seconds);
    }
    return;
  }
  const double forces_before = s.timings.forces;
  ParticleOde<Executor> ode(model_, run.particles, run.inverse_mass,
                            ForceScratch{s.mass.data(),
                                         {s.fx.data(), s.fy.data(), s.fz.data()},
                                         run.age,
                                         sink(s.timings.forces)},
                            time_, steps_);
  timed(seconds, [&] {
    // The Euler methods and RK4 skip writing dx/dt: their updates read it where the gather
    // makes it.
    if (method == Integrator::euler || method == Integrator::symplectic_euler) {
      fused_particle_euler_step(ode, method == Integrator::symplectic_euler, h);
    } else if (method == Integrator::rk4) {
      fused_particle_rk4_step(ode, h, s.workspace);
    } else if (!implicit) {
      plume::step(method, ode, h, s.workspace);
    } else {
      particle_implicit_euler_step<Executor>(ode, run.inverse_mass, velocity_damping(model_.forces), h, s.workspace);
    }
  });
  if (seconds) *seconds -= s.timings.forces - forces_before;
}

// After the step: the lecture's post-step collision projection, planes then colliders.
template <class Executor>
void ParticleSystem::collide(const Run& run, Scratch& s) {
  const std::size_t planes = model_.planes.size();
  if (planes == 0 && model_.colliders.empty()) return;
  const ParticleSpan start{run.particles.n, s.start_x.data(), s.start_y.data(), s.start_z.data(),
                           s.start_vx.data(), s.start_vy.data(), s.start_vz.data()};
  // Plane p's impacts are reported as collider (colliders + p) of the events.
  const auto plane_id = static_cast<std::uint32_t>(model_.colliders.colliders().size());
  Executor::blocks(run.particles.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    const std::size_t first = run.begin + b;
    const ParticleSpan particles = run.particles.subspan(b, e - b);
    std::uint8_t* const dying = run.dying + b;
    ContactSink sink;
    if (contacts_) {
      sink = {&contacts_->local(), contacts_->reaction(), first, pool_.serial() + first,
              pool_.column(Attribute::inverse_mass) + first};
    }
    for (std::size_t p = 0; p < planes; ++p) {
      const std::uint32_t* contact = s.contact[p].data() + b;
      if (contacts_) {
        record_plane_impacts(model_.planes[p], plane_id + static_cast<std::uint32_t>(p), contact, particles, dying,
                             sink);
      }
      plume::collide(model_.planes[p], contact, particles,
                     StepStart{s.start_x.data() + b, s.start_y.data() + b, s.start_z.data() + b});
    }
    if (model_.colliders.empty()) return;
    model_.colliders.collide(particles, start.subspan(b, e - b), dying, contacts_ ? &sink : nullptr);
  });
}

// Then life: age, mark the dying, and look the part.
template <class Executor>
void ParticleSystem::age(double h, StepLook look, const Run& run, Scratch& s) {
  if (!pool_.has(Attribute::age)) return;
  const float step = static_cast<float>(h);
  Executor::blocks(run.particles.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    const LifeColumns life = life_columns(pool_, run.begin + b, e - b);
    if (look == StepLook::defer) {
      age_particles(life, step, nullptr);
      return;
    }
    age_particles(life, step, s.normalised_age.data() + b);
    apply_attributes_over_life(model_.look, life, s.normalised_age.data() + b);
  });
}

void ParticleSystem::apply_look() {
  if (!pool_.has(Attribute::age)) return;
  parallel_blocks(pool_.alive(), kTile, [&](std::size_t b, std::size_t e) {
    for (std::size_t tile = b; tile < e; tile += kTile) {
      const LifeColumns life = life_columns(pool_, tile, std::min(e, tile + kTile) - tile);
      float normalised[kTile];
      normalise_ages(life, normalised);
      apply_attributes_over_life(model_.look, life, normalised);
    }
  });
}

// Serial, in index order: deaths are recorded and survivors packed the same way whatever
// the threads did.
void ParticleSystem::compact() {
  const std::size_t n = pool_.alive();
  if (keep_deaths_) {
    deaths_.clear();
    const std::uint8_t* marks = pool_.marks();
    const float* x = pool_.column(Attribute::px);
    const float* y = pool_.column(Attribute::py);
    const float* z = pool_.column(Attribute::pz);
    const float* vx = pool_.column(Attribute::vx);
    const float* vy = pool_.column(Attribute::vy);
    const float* vz = pool_.column(Attribute::vz);
    const std::uint64_t* serial = pool_.serial();
    // memchr skips the long runs of survivors at memory speed.
    for (const void* hit = std::memchr(marks, 1, n); hit != nullptr;) {
      const auto i = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - marks);
      deaths_.push_back({x[i], y[i], z[i], vx[i], vy[i], vz[i], serial[i]});
      hit = i + 1 < n ? std::memchr(marks + i + 1, 1, n - i - 1) : nullptr;
    }
  }
  pool_.compact();
}

void ParticleSystem::step(Integrator method, double h, StepLook look) {
  guarded_ = 0;
  if (fluid_) {
    timed(sink(timings_.interact), [&] { fluid_->step(pool_, h); });
    particle_steps_ += pool_.alive();
    time_ += h;
    return;
  }
  if (interactions_) {
    timed(sink(timings_.interact), [&] { interactions_->kick(model_.interactions, pool_, static_cast<float>(h)); });
  }
  const std::size_t n = pool_.alive();
  model_.colliders.advance(static_cast<float>(h));
  // Room to keep the colliders' answers for particles at rest, once (the pool never grows).
  if (model_.rest_check_every > 0 && !model_.colliders.empty() && hold_memo_.size() < pool_.capacity()) {
    hold_memo_.assign(pool_.capacity(), HoldMemo{});
  }
  if (model_.springs.empty()) {
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    // One chunk per task: a chunk's whole step is tens of microseconds of work.
    parallel_blocks(chunks, 1, [&](std::size_t first, std::size_t last) {
      Scratch& scratch = chunk_scratch_->per_thread.local();
      for (std::size_t c = first; c != last; ++c) {
        const std::size_t end = std::min(n, (c + 1) * kChunk);
        for (std::size_t tile = c * kChunk; tile < end; tile += kTile) {
          advance_range<SerialExecutor>(method, h, look, tile, std::min(end, tile + kTile), scratch);
        }
      }
    });
  } else {
    advance_range<ParallelExecutor>(method, h, look, 0, n, *pool_scratch_);
  }
  if (contacts_) contacts_->gather();
  // Drains, and impacts that kill, kill particles of pools that do not age, too.
  const bool kills = model_.colliders.kills() || (contacts_ && contacts_->reaction().kill);
  if (pool_.has(Attribute::age) || kills) timed(sink(timings_.compact), [&] { compact(); });
  bool beyond_guard = std::exchange(pool_scratch_->beyond_guard, false);
  for (Scratch& scratch : chunk_scratch_->per_thread) {
    rested_particle_steps_ += scratch.rested;
    scratch.rested = 0;
    beyond_guard = std::exchange(scratch.beyond_guard, false) || beyond_guard;
  }
  // Every survivor was checked in its tile, and compact() packed them to the front.
  if (guard_ && !beyond_guard) guarded_ = pool_.alive();
  if (measuring_) {
    for (Scratch& scratch : chunk_scratch_->per_thread) {
      timings_ += scratch.timings;
      scratch.timings = {};
    }
    timings_ += pool_scratch_->timings;
    pool_scratch_->timings = {};
  }
  particle_steps_ += n;
  ++steps_;
  time_ += h;
}

}  // namespace plume
