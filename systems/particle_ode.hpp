#pragma once
// The lecture's particle system as an OdeSystem over a run of particles of a pool:
// dimension 6n, state (x, v), derivative (v, f/m). Its current state is the pool's own
// columns (a ParticleSpan): get_state and set_state copy between them and a solver's work
// states, and state() hands them out for the solvers that update a state in place.
//
// derivative() runs the lecture's three phases, each a loop over blocks run by the
// Executor: clear the force accumulators; accumulate every force; gather v and f/m into
// the derivative. Inside a chunk (SerialExecutor) the phases stream a few tens of KiB that
// stay in cache; over a whole pool (ParallelExecutor) each phase is a parallel_blocks loop
// (core/parallel.hpp), and the barrier between phases is what lets springs read every
// particle's position.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "core/column_algebra.hpp"
#include "core/column_state.hpp"
#include "core/parallel.hpp"
#include "core/particle_block.hpp"
#include "core/particle_span.hpp"
#include "systems/particle_model.hpp"
#include "systems/phase_timer.hpp"

namespace plume {

// Force accumulation runs every field over a block while it is in L1: 1024 particles are
// 4 KiB a column, and a block reads 7 columns and writes 3.
inline constexpr std::size_t kForceGrain = 1024;
// A spring gather touches a few neighbours per particle: blocks of 256 keep the task count
// moderate for a 64x64 cloth (16 tasks) and balanced for larger meshes.
inline constexpr std::size_t kSpringGrain = 256;

// Per-particle scratch the derivative writes: mass (0 when pinned) and force accumulators;
// and beside it what the fields read that is not state: the particles' ages (null when the
// pool keeps none) and a clock for the force phase (null when nobody measures it).
struct ForceScratch {
  float* mass = nullptr;
  float* f[3] = {nullptr, nullptr, nullptr};
  const float* age = nullptr;
  double* force_seconds = nullptr;
};

template <class Executor>
class ParticleOde {
 public:
  using State = ColumnState<float>;
  using Algebra = ColumnAlgebra<float, Executor>;
  static constexpr bool second_order = true;

  // `step` is the system's step number, for fields evaluated every few steps.
  ParticleOde(const ParticleModel& model, const ParticleSpan& particles, const float* inverse_mass,
              const ForceScratch& scratch, double t, std::uint64_t step)
      : model_(model), current_(particles),
        live_(State::view({particles.x, particles.y, particles.z, particles.vx, particles.vy, particles.vz},
                          particles.n)),
        inverse_mass_(inverse_mass), scratch_(scratch), t_(t), step_(step) {}

  [[nodiscard]] std::size_t dimension() const { return current_.n * State::kColumns; }
  [[nodiscard]] double time() const { return t_; }
  void set_time(double t) { t_ = t; }
  void get_state(State& x) const {
    Executor::blocks(current_.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < State::kColumns; ++c) std::copy(current_.column(c) + b, current_.column(c) + e, x.column(c) + b);
    });
  }
  // The pool's own columns as a State, for solvers that update them in place.
  [[nodiscard]] State& state() noexcept { return live_; }
  void set_state(const State& x) {
    Executor::blocks(current_.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < State::kColumns; ++c) std::copy(x.column(c) + b, x.column(c) + e, current_.column(c) + b);
    });
  }

  void derivative(State& out) {
    accumulate_forces();
    gather(out);
  }

  // Phases 1 and 2 of derivative(): afterwards force(c) holds f at the current state and
  // time. For solvers that fuse the gather into their update (particle_euler.hpp).
  void accumulate_forces() {
    const std::size_t n = current_.n;
    float* const* f = scratch_.f;
    // Phase 1: clear the accumulators.
    Executor::blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (float* c : {f[0], f[1], f[2]}) std::fill(c + b, c + e, 0.0f);
    });
    // Phase 2: accumulate, field after field on each block while it is in cache.
    timed(scratch_.force_seconds, [&] {
      Executor::blocks(n, kForceGrain, [&](std::size_t b, std::size_t e) {
        ParticleBlock block{e - b,
                            current_.x + b, current_.y + b, current_.z + b,
                            current_.vx + b, current_.vy + b, current_.vz + b,
                            scratch_.mass + b, f[0] + b, f[1] + b, f[2] + b,
                            scratch_.age ? scratch_.age + b : nullptr};
        for (const ForceField& force : model_.forces) accumulate(force, block, t_, step_);
      });
      if (!model_.springs.empty()) {
        const float* const x[3] = {current_.x, current_.y, current_.z};
        const float* const v[3] = {current_.vx, current_.vy, current_.vz};
        Executor::blocks(n, kSpringGrain, [&](std::size_t b, std::size_t e) {
          model_.springs.accumulate(b, e, x, v, f);
        });
      }
    });
  }

  // Phase 3 of derivative(): gather dx/dt = v and dv/dt = f/m (a pinned particle has 1/m = 0).
  void gather(State& out) const {
    float* const* f = scratch_.f;
    Executor::blocks(current_.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < 3; ++c) {
        const float* v = current_.column(3 + c);
        std::copy(v + b, v + e, out.column(c) + b);
        const float* fc = f[c];
        float* a = out.column(3 + c);
        for (std::size_t i = b; i < e; ++i) a[i] = fc[i] * inverse_mass_[i];
      }
    });
  }

  [[nodiscard]] const ParticleSpan& particles() const noexcept { return current_; }
  [[nodiscard]] const float* inverse_mass() const noexcept { return inverse_mass_; }
  // The accumulators x, y, z that accumulate_forces() fills.
  [[nodiscard]] const float* force(std::size_t c) const noexcept { return scratch_.f[c]; }

 private:
  const ParticleModel& model_;
  ParticleSpan current_;
  State live_;  // a view of current_'s columns
  const float* inverse_mass_;
  ForceScratch scratch_;
  double t_;
  std::uint64_t step_;
};

}  // namespace plume
