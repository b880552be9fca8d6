#pragma once
// Aggregation multigrid as a conjugate-gradient preconditioner for the implicit spring
// step's block systems. Block Jacobi takes hundreds of iterations on a stiff cloth: its
// error after a few sweeps is smooth across the sheet (whole regions moving together), and
// a local smoother shrinks such error only by ~1 - c (h/L)^2 a sweep. A coarser level sees
// that error as rough and removes it.
//
// Levels are built from the matrix's pattern alone, once per pinning (Vanek, Mandel and
// Brezina's greedy aggregation, unsmoothed): in row order, a row whose neighbours are all
// free starts an aggregate of itself and its neighbours; a row left over joins the
// aggregate of its first aggregated neighbour. P maps an aggregate's velocity (3 values) to
// each member unchanged, and the coarse matrix is the Galerkin product A_c = P^T A P: the
// sum of the members' blocks, each landing in the block of the aggregates it couples.
// Aggregating again until a few dozen rows are left, the last level is solved by a dense
// Cholesky factorisation.
//
// One preconditioning is a symmetric W-cycle: on each level z = w D^-1 r (block Jacobi
// pre-smoothing from zero), r_c = P^T (r - A z), the next level solves for z_c (twice,
// the second time for the first's residual, below the finest), z += s P z_c (s = 1.5
// lengthens the piecewise-constant correction), and z += w D^-1 (r - A z) (post-smoothing,
// the pre-smoothing's adjoint). M^-1 is then a fixed symmetric positive definite operator,
// as conjugate gradient needs.
// Every loop writes disjoint rows in a fixed order, so the result does not depend on the
// thread count; the levels' storage is sized when built, so a step allocates nothing.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "systems/block_preconditioner.hpp"
#include "systems/block_sparse_matrix.hpp"

namespace plume {

class AggregationMultigrid final : public BlockPreconditioner {
 public:
  // Builds the levels for the fine matrix's pattern. The matrix must outlive the use.
  // strong[k] (one per fine block, or empty for all) marks the couplings aggregates follow.
  void build(const BlockSparseMatrix& fine, std::vector<std::uint8_t> strong = {});
  // Refreshes every level from the fine matrix's current values.
  void update();
  void apply(const double* r, double* z) override;

  [[nodiscard]] std::size_t levels() const noexcept { return levels_.size(); }

 private:
  struct Level {
    const BlockSparseMatrix* matrix = nullptr;  // the fine matrix, or `own` below it
    BlockSparseMatrix own;
    std::vector<std::uint8_t> strong;  // per block: aggregates follow it (empty: every block)
    std::vector<Eigen::Matrix3d> inverse_diagonal;
    // Towards the next level (empty on the last).
    std::vector<std::uint32_t> aggregate_of;  // row -> next level's row
    std::vector<std::uint32_t> member_start;  // next level's row -> first of its members
    std::vector<std::uint32_t> members;       // rows, grouped by aggregate, ascending
    std::vector<std::uint32_t> coarse_block;  // block -> the next level's block it adds to
    Eigen::VectorXd r, z, w;                  // this level's right-hand side, solution, scratch
    Eigen::VectorXd r_first, z_first;         // the first cycle's, in a W-cycle
  };

  void coarsen(Level& level, Level& next);
  void galerkin(const Level& level, Level& next);
  void cycle(std::size_t k);

  std::vector<Level> levels_;
  Eigen::MatrixXd coarsest_;
  Eigen::LLT<Eigen::MatrixXd> coarsest_factor_;
};

}  // namespace plume
