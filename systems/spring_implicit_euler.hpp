#pragma once
// Implicit Euler for spring-mass systems, after Baraff & Witkin, "Large Steps in Cloth
// Simulation" (SIGGRAPH 1998). One linearised backward-Euler step solves
//
//     (M - h df/dv - h^2 df/dx) dv = h (f0 + h df/dx v0),   v1 = v0 + dv,  x1 = x0 + h v1,
//
// with the analytic spring Jacobians. For a spring a-b with u = (x_a - x_b)/|l|:
//
//     df_a/dx_a = -k_s [ max(0, 1 - r/|l|) (I - u u^T) + u u^T ],   df_a/dv_a = -k_d u u^T,
//
// and df_a/dx_b = -df_a/dx_a (likewise for v). Clamping the transverse term of a compressed
// spring at zero keeps the matrix symmetric positive definite, so conjugate gradient
// applies. Drag and wind add their -c I to df/dv; other fields are taken explicitly.
//
// Pinned particles (inverse mass 0) are filtered out, as the paper's constraint filter does
// for a fully constrained particle: their dv is zero, so their rows and columns leave the
// system. The sparsity pattern is built once per pinning; each step fills the values in
// parallel, one particle's rows per task (each row gathers its own springs: no races), and
// solves in double precision by conjugate gradient (block_conjugate_gradient.hpp),
// preconditioned by aggregation multigrid (aggregation_multigrid.hpp: a stiff cloth's
// solve drops from ~200 block-Jacobi iterations to a few dozen) and warm-started from the
// previous step's dv. After the first
// step (or a change of pinning) a step allocates nothing, and its result does not depend
// on the thread count.
//
// A step reads as its three phases: assemble (the pattern when the pinning changed, the
// forces, then the block rows of the system and its right-hand side), solve (the block
// conjugate gradient for dv) and apply (v += dv, then x += h v).
//
// step_bdf2() takes Choi and Ko's second-order backward difference (BDF2, "Stable but
// Responsive Cloth", SIGGRAPH 2002) on the same machinery. At a fixed step h, with
// b = 2h/3 and the state one step back (x_{n-1}, v_{n-1}) from the mesh's SpringHistory,
//
//     x_{n+1} = x_n + (x_n - x_{n-1})/3 + b v_{n+1},
//     v_{n+1} = v_n + (v_n - v_{n-1})/3 + b M^-1 f(x_{n+1}, v_{n+1}).
//
// Linearising f about (x_n, v_n), f ~ f0 + df/dx (x_{n+1} - x_n) + df/dv dv, gives for
// dv = v_{n+1} - v_n the same matrix as implicit Euler's with b in place of h:
//
//     (M - b df/dv - b^2 df/dx) dv = M (v_n - v_{n-1})/3 + b f0
//                                    + b df/dx ((x_n - x_{n-1})/3 + b v_n),
//
// so the pattern, the multigrid and the conjugate gradient are shared, and each spring's
// rows gather one more term. The solve is warm-started from the last velocity change
// v_n - v_{n-1}, read from the history, so a system restored with its history continues
// bit-identically. Without a history that holds (the first step, a new h), the step is
// implicit Euler's; either way it leaves the history one step back from the new state.
// Pinned particles move as under implicit Euler, x += h v.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/aligned_buffer.hpp"
#include "core/particle_span.hpp"
#include "systems/aggregation_multigrid.hpp"
#include "systems/block_conjugate_gradient.hpp"
#include "systems/block_sparse_matrix.hpp"
#include "systems/particle_model.hpp"
#include "systems/spring_history.hpp"

namespace plume {

class SpringImplicitEuler {
 public:
  // Advances `state` (positions and velocities of every particle the springs index) by h.
  // `mass` holds 1/inverse_mass, 0 where pinned. With `seconds` given, each phase adds the
  // seconds it took to *seconds (systems/phase_timer.hpp); without, no clock is read.
  // `step` is the system's step number, for fields evaluated every few steps.
  void step(const ParticleModel& model, const ParticleSpan& state, const float* inverse_mass, const float* mass,
            double t, std::uint64_t step, double h, double* seconds = nullptr);
  // Advances `state` by h with BDF2 (implicit Euler while `history` does not hold), and
  // leaves in `history` the state it started from.
  void step_bdf2(const ParticleModel& model, const ParticleSpan& state, const float* inverse_mass, const float* mass,
                 double t, std::uint64_t step, double h, SpringHistory& history, double* seconds = nullptr);

  // Conjugate-gradient iterations and relative residual of the last step's solve.
  [[nodiscard]] int last_iterations() const noexcept { return iterations_; }
  [[nodiscard]] double last_residual() const noexcept { return residual_; }

  // The last step's dv over the free particles (empty before the first step): the next
  // solve's initial guess, which a checkpoint keeps so that a resumed run solves alike.
  [[nodiscard]] std::span<const double> warm_start() const noexcept { return {dv_.data(), std::size_t(dv_.size())}; }
  // Builds the pattern for the pinning in `inverse_mass` (n particles) and takes `dv` as the
  // warm start, as if the step that left it had just run. False (nothing taken) when `dv`
  // does not have three values per free particle.
  bool restore_warm_start(const SpringSet& springs, const float* inverse_mass, std::size_t n,
                          std::span<const double> dv);

 private:
  // The phases of step() and step_bdf2(), in order; `bdf2` is the history a BDF2 step
  // reads, null for an implicit Euler step, and apply() records the step in `record`.
  void assemble(const ParticleModel& model, const ParticleSpan& state, const float* inverse_mass, const float* mass,
                double t, std::uint64_t step, double h, const SpringHistory* bdf2);
  void solve();
  void apply(const ParticleSpan& state, double h, bool bdf2, SpringHistory* record) const;

  // Parts of assemble().
  void build_pattern(const SpringSet& springs, const float* inverse_mass, std::size_t n);
  // The force fields' forces into f_; the springs' are added in double where assemble()
  // linearises them.
  void accumulate_fields(const ParticleModel& model, const ParticleSpan& state, const float* mass, double t,
                         std::uint64_t step);

  std::vector<std::uint8_t> pinned_;            // the pinning the pattern was built for
  std::vector<std::int32_t> unknown_of_;        // particle -> free index, -1 if pinned
  std::vector<std::uint32_t> particle_of_;      // free index -> particle
  std::vector<std::int32_t> block_of_incidence_;  // per incidence: the neighbour's block, -1 if pinned
  std::vector<std::uint32_t> incidence_start_;  // particle -> first incidence (as in SpringSet)
  BlockSparseMatrix system_;  // one block row per free particle
  Eigen::VectorXd rhs_, dv_;
  AggregationMultigrid preconditioner_;
  BlockConjugateGradient solver_;
  double mass_norm_ = 0.0;  // sqrt(sum m^2) over the free particles' degrees of freedom
  AlignedBuffer<float> f_[3];  // the force fields' forces
  int iterations_ = 0;
  double residual_ = 0.0;
};

}  // namespace plume
