#pragma once
// Preconditioned conjugate gradient for the symmetric positive definite systems of the
// implicit spring step: a block-sparse matrix of 3x3 blocks (systems/block_sparse_matrix.hpp,
// one block row per free particle) and a preconditioner M (systems/block_preconditioner.hpp:
// block Jacobi, or aggregation multigrid).
//
//   r = b - A x,  z = M^-1 r,  p = z;  repeat:  a = r.z / p.Ap,  x += a p,  r -= a Ap,
//   until |r| <= tolerance |b|:  z = M^-1 r,  p = z + (r.z)_new / (r.z)_old p.
//
// The stopping test is on the true residual r, whatever the preconditioner, so a stronger
// preconditioner buys fewer iterations, never a looser answer. Every vector loop is a
// parallel loop over rows; dot products are summed per fixed block of kDotBlock rows and
// the partial sums added serially in block order, so the iterates are bit-identical at any
// thread count. A solve of more than one block holds the arena's threads in one team for
// all its passes (core/pass_team.hpp), and the preconditioner's passes run in it too. The
// work vectors are sized once (reserve) and reused: a solve allocates nothing.
#include <Eigen/Core>
#include <vector>

#include "systems/block_preconditioner.hpp"
#include "systems/block_sparse_matrix.hpp"

namespace plume {

class BlockConjugateGradient {
 public:
  struct Result {
    int iterations = 0;
    double relative_residual = 0.0;  // |b - A x| / |b|
  };

  // Sizes the work vectors for `unknowns` (a multiple of 3).
  void reserve(Eigen::Index unknowns);

  // Solves A x = b starting from the guess in x, to |b - A x| <= tolerance |b| or
  // max_iterations.
  Result solve(const BlockSparseMatrix& a, BlockPreconditioner& m, const Eigen::VectorXd& b, Eigen::VectorXd& x,
               double tolerance, int max_iterations);

 private:
  Result iterate(PassTeam& team, const BlockSparseMatrix& a, BlockPreconditioner& m, const Eigen::VectorXd& b,
                 Eigen::VectorXd& x, double tolerance, int max_iterations);

  Eigen::VectorXd r_, z_, p_, q_;
  std::vector<double> partial_;  // a reduction's sum over each block of rows
};

}  // namespace plume
