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
// The levels, the fine one included, are kept and cycled in single precision
// (float_block_matrix.hpp): the cycle is bound by its block products, which take a third of
// the instructions in float SIMD, and conjugate gradient still solves the double system. A
// system small enough for one level is solved by its dense factor, in double.
// Every loop writes disjoint rows in a fixed order, so the result does not depend on the
// thread count; the levels' storage is sized when built, so a step allocates nothing.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "systems/block_preconditioner.hpp"
#include "systems/block_sparse_matrix.hpp"
#include "systems/float_block_matrix.hpp"

namespace plume {

class AggregationMultigrid final : public BlockPreconditioner {
 public:
  // Builds the levels for the fine matrix's pattern. The matrix must outlive the use.
  // strong[k] (one per fine block, or empty for all) marks the couplings aggregates follow.
  void build(const BlockSparseMatrix& fine, std::vector<std::uint8_t> strong = {});
  // Refreshes every level from the fine matrix's current values: update_fine_rows over all
  // rows, then update_coarse_levels.
  void update();
  // Refreshes the finest level's rows [begin, end) from the fine matrix's current values.
  // Disjoint ranges may be refreshed in parallel, so the assembly that has just written a
  // range of rows can refresh them while they are in its cache.
  void update_fine_rows(std::size_t begin, std::size_t end);
  // Refreshes the coarser levels, once every fine row is refreshed.
  void update_coarse_levels();
  double apply(const double* r, double* z, PassTeam& team) override;

  [[nodiscard]] std::size_t levels() const noexcept { return levels_.size(); }

 private:
  using Row = FloatBlockMatrix::Row;

  struct Level {
    FloatBlockMatrix matrix;
    std::vector<std::uint8_t> strong;  // per block: aggregates follow it (empty: every block)
    std::vector<FloatBlockMatrix::Block> inverse_diagonal;
    // Towards the next level (empty on the last).
    std::vector<std::uint32_t> aggregate_of;  // row -> next level's row
    std::vector<std::uint32_t> member_start;  // next level's row -> first of its members
    std::vector<std::uint32_t> members;       // rows, grouped by aggregate, ascending
    std::vector<std::uint32_t> coarse_block;  // block -> the next level's block it adds to
    std::vector<Row> r, w;                    // this level's right-hand side and scratch
    std::vector<Row> z;                       // its solution (empty on the finest: the caller's)
    std::vector<Row> r_second, z_second;      // the second visit's, in a W-cycle (between levels only)
  };

  void coarsen(Level& level, Level& next);
  void galerkin(const Level& level, Level& next);
  double cycle(std::size_t k, PassTeam& team, bool second, const double* fine_r = nullptr, double* fine_z = nullptr);
  void solve_coarsest(const Row* r, Row* z);

  const BlockSparseMatrix* fine_ = nullptr;
  std::vector<Level> levels_;
  Eigen::MatrixXd coarsest_;
  Eigen::LLT<Eigen::MatrixXd> coarsest_factor_;
  Eigen::VectorXd coarsest_solution_;
  std::vector<double> partial_;  // r.z of each block of fine rows, from the post-smoothing
};

}  // namespace plume
