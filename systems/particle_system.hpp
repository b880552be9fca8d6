#pragma once
// ParticleSystem: a pool of particles, what acts on them, and their clock.
//
// step() advances every live particle by h with a chosen integrator and then projects them
// out of the planes and the colliders (which move first, core/colliders/collider_set.hpp). Two paths, one solver code:
//   - Without springs every particle's motion is its own small ODE, so the pool is cut into
//     fixed chunks of kChunk particles, one task's work, and each chunk is stepped a tile of
//     256 particles at a time: the whole step runs on one tile in L1 (integrate, with all
//     stages and all three derivative phases, then collide, age and look). The pool streams
//     through memory once per step.
//   - With springs the particles are coupled, so the step runs over the whole pool, each
//     derivative phase a parallel loop with a barrier after it.
// Integrator::implicit_euler is Baraff and Witkin's linearised backward Euler: with springs
// the sparse solve of spring_implicit_euler.hpp over the whole pool, without springs its
// diagonal case per chunk (particle_implicit_euler.hpp). Either way drag and wind are taken
// implicitly and the other fields explicitly, and contacts are classified before the step
// and resolved after it, as for the explicit methods.
// Integrator::bdf2 is Choi and Ko's second-order backward difference on the same sparse
// solve, for springs (spring_implicit_euler.hpp); its history, the state one step back, is
// part of the system's state (spring_history()). Pools without springs, which spawn and
// die, keep no history: bdf2 steps them with implicit Euler's diagonal case.
// Chunk boundaries are fixed multiples of kChunk and nothing is reduced across particles,
// so the result is bit-identical for any number of threads.
//
// Pools that keep ages (ColumnGroup::life) also live and die: inside the parallel pass each
// particle ages by h, is marked to die once its age reaches its lifetime (a byte of its own:
// no races), and takes its look for its age (systems/attributes_over_life.hpp) unless the
// step defers it (StepLook). After the
// pass, serially: the dying are recorded in index order if deaths are kept (for sub-emitters)
// and compacted away (ParticlePool::compact), so the survivors' order never depends on threads.
//
// A fluid model (model.fluid) is stepped by its own method instead, in the substeps its sound
// speed needs (systems/fluid/sph_fluid.hpp); the integrator does not apply to it.
//
// Forces between particles (model.interactions) come first, pool-wide: a kick from the
// neighbours of each particle (systems/interaction_step.hpp), timed into interact.
//
// So a step reads as its phases, each a function of its own and timed by timed()
// (systems/phase_timer.hpp) into its StepTimings field while measuring: classify, integrate,
// collide and age over each range of particles (advance_range), then compact over the pool.
// The phase before them all, emit, belongs to the effect that owns the system: it spawns into
// pool() between steps and times that itself.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/colliders/contact_event.hpp"
#include "core/integrator.hpp"
#include "core/particle_pool.hpp"
#include "systems/particle_death.hpp"
#include "systems/numerical_guard.hpp"
#include "systems/particle_model.hpp"
#include "systems/particle_rest.hpp"
#include "systems/spring_history.hpp"
#include "systems/step_timings.hpp"

namespace plume {

// 1024 particles: microseconds of work a task (tens for RK4), enough to hide its overhead; the
// chunk's tiles (particle_system.cpp) are what is sized to the cache.
inline constexpr std::size_t kChunk = 1024;

class SpringImplicitEuler;
class InteractionStep;
class SphFluid;
class ContactLog;

// Whether a step ends by giving each particle the look for its age (colour, alpha, size:
// systems/attributes_over_life.hpp). The look is a function of the age alone, so a host that
// draws once after several steps defers it on all but the last and gets the same pool.
enum class StepLook { apply, defer };

class ParticleSystem {
 public:
  // The clock starts at start_time (time-dependent fields see scene time). Throws
  // std::invalid_argument when the model's look needs columns the pool lacks (a colour
  // ramp, alpha curve or flicker needs colour and life; a size curve size and life), or
  // flickers without an alpha curve.
  ParticleSystem(const PoolDescription& pool, ParticleModel model, double start_time = 0.0);
  ~ParticleSystem();
  ParticleSystem(ParticleSystem&&) noexcept;
  ParticleSystem& operator=(ParticleSystem&&) noexcept;

  [[nodiscard]] ParticlePool& pool() noexcept { return pool_; }
  [[nodiscard]] const ParticlePool& pool() const noexcept { return pool_; }
  [[nodiscard]] const ParticleModel& model() const noexcept { return model_; }
  // The colliders, for a host that moves them between steps.
  [[nodiscard]] ColliderSet& colliders() noexcept { return model_.colliders; }
  [[nodiscard]] double time() const noexcept { return time_; }

  // Empties the pool and the death record and sets the clock to t, keeping every buffer:
  // a reused system starts again without allocating.
  void restart(double t) noexcept;

  // Advances the live particles by h seconds. Runs in the caller's task arena.
  void step(Integrator method, double h, StepLook look = StepLook::apply);
  // Gives every live particle the look for its age now: after steps that deferred it.
  void apply_look();

  // With deaths kept, each step records the particles it removed, in index order, for
  // deaths(). The record is sized to the pool's capacity once, here.
  void keep_deaths(bool keep);
  [[nodiscard]] std::span<const ParticleDeath> deaths() const noexcept { return deaths_; }

  // With contacts kept, each step records its impacts on the colliders
  // (core/colliders/contact_event.hpp): the first `budget` in pool order, for contacts(),
  // the rest counted in contacts_dropped(); and every impacted particle reacts as `reaction`
  // says, kept or not. Bit-identical at any thread count (systems/contact_log.hpp).
  void keep_contacts(std::size_t budget, ContactReaction reaction = {});
  [[nodiscard]] std::span<const ContactEvent> contacts() const noexcept;
  [[nodiscard]] std::uint64_t contacts_dropped() const noexcept;

  // With a guard's limits, each step checks every tile it stepped against them
  // (systems/numerical_guard.hpp) while the tile is in cache; guarded() is then how many of
  // the pool's leading particles the last step found within them: all it left alive, or 0
  // when it saw one beyond. Emitted particles, appended after the step, are not among them.
  void set_guard(const GuardLimits& limits) noexcept { guard_ = limits; }
  [[nodiscard]] std::size_t guarded() const noexcept { return guarded_; }

  // Per-phase timings, summed over the steps taken while measuring (off by default: it
  // costs a few clock reads per chunk).
  void measure_phases(bool on) noexcept { measuring_ = on; }
  [[nodiscard]] const StepTimings& timings() const noexcept { return timings_; }
  // Particles stepped, summed over steps: the work done, whatever the threads.
  [[nodiscard]] std::uint64_t particle_steps() const noexcept { return particle_steps_; }
  // The liquid's method when the model is a fluid (its densities, pressures, substeps), else null.
  [[nodiscard]] const SphFluid* fluid() const noexcept { return fluid_.get(); }
  // Conjugate-gradient iterations of the last implicit Euler or BDF2 step on springs (0 before one).
  [[nodiscard]] int last_solver_iterations() const noexcept;
  // BDF2's history on springs: state like the pool's, for a checkpoint to save and restore
  // with it (clear() it after setting the pool's state by other means).
  [[nodiscard]] SpringHistory& spring_history() noexcept { return spring_history_; }
  [[nodiscard]] const SpringHistory& spring_history() const noexcept { return spring_history_; }

  // What a checkpoint keeps beyond the pool: the clock, work and step counts, and the implicit
  // solver's warm start on springs (empty until its first step).
  void restore_clock(double time, std::uint64_t particle_steps, std::uint64_t steps) noexcept;
  // Steps taken: which tiles at rest are checked this step (systems/particle_rest.hpp).
  [[nodiscard]] std::uint64_t steps() const noexcept { return steps_; }
  // Particles that rested instead of stepping, summed over this system's steps.
  [[nodiscard]] std::uint64_t rested_particle_steps() const noexcept { return rested_particle_steps_; }
  [[nodiscard]] std::span<const double> implicit_warm_start() const noexcept;
  // Takes `dv` as the implicit solver's warm start for the pool as it is now; false when it
  // does not fit the pool's free particles.
  bool restore_implicit_warm_start(std::span<const double> dv);

 private:
  struct Scratch;
  struct ChunkScratches;
  struct Run;  // the particles [begin, end) one advance_range call steps

  // The step over particles [begin, end): its phases below, in order.
  template <class Executor>
  void advance_range(Integrator method, double h, StepLook look, std::size_t begin, std::size_t end,
                     Scratch& scratch);
  // The masses the fields scale by, and where each particle stands against each plane.
  template <class Executor>
  void classify(const Run& run, Scratch& scratch);
  // The integrator's step; it times itself (the force evaluations inside time themselves).
  template <class Executor>
  void integrate(Integrator method, double h, const Run& run, Scratch& scratch);
  // Whether the range's particles at rest skip integrate and collide this step, which of
  // them do not (into scratch.awake; returns how many), and the step of those alone.
  [[nodiscard]] bool may_rest(Integrator method, const Run& run) const noexcept;
  std::size_t list_awake(const Run& run, Scratch& scratch) const noexcept;
  void step_awake(Integrator method, double h, const Run& run, std::size_t awake, Scratch& scratch);
  // The post-step projection out of the planes.
  template <class Executor>
  void collide(const Run& run, Scratch& scratch);
  // Ageing, kill marks and, unless deferred, the look for the age.
  template <class Executor>
  void age(double h, StepLook look, const Run& run, Scratch& scratch);
  // After every range, serially: record the dying and pack the survivors.
  void compact();
  // Where a phase adds its seconds: the field while measuring, nowhere otherwise.
  [[nodiscard]] double* sink(double& field) const noexcept { return measuring_ ? &field : nullptr; }

  ParticlePool pool_;
  ParticleModel model_;
  double time_ = 0.0;
  std::unique_ptr<ChunkScratches> chunk_scratch_;  // one per worker thread
  std::unique_ptr<Scratch> pool_scratch_;          // the coupled path's, pool-wide
  std::unique_ptr<SpringImplicitEuler> implicit_;  // the coupled path's implicit solver, made on first use
  SpringHistory spring_history_;                   // BDF2's state one step back, on springs
  std::unique_ptr<InteractionStep> interactions_;  // forces between neighbours, when the model has any
  std::unique_ptr<SphFluid> fluid_;                // the liquid's method, when the model is a fluid
  bool keep_deaths_ = false;
  std::vector<ParticleDeath> deaths_;
  std::unique_ptr<ContactLog> contacts_;  // the step's impacts, when kept
  std::optional<GuardLimits> guard_;
  std::size_t guarded_ = 0;
  bool measuring_ = false;
  StepTimings timings_;
  std::uint64_t particle_steps_ = 0;
  std::uint64_t steps_ = 0;
  std::uint64_t rested_particle_steps_ = 0;
  // Per pool slot, the colliders' last answer for a still particle: a cache, written by the
  // tiles that own the slots (list_awake is const), so mutable.
  mutable std::vector<HoldMemo> hold_memo_;
};

}  // namespace plume
