#pragma once
// Preconditioned conjugate gradient for the symmetric positive definite systems of the
// implicit spring step: a row-major sparse matrix made of 3x3 blocks (one block row per
// free particle), preconditioned by the inverses of its 3x3 diagonal blocks (block Jacobi:
// it undoes each particle's own mass-spring coupling across x, y and z, which plain Jacobi
// leaves to the iteration).
//
//   r = b - A x,  z = P r,  p = z;  repeat:  a = r.z / p.Ap,  x += a p,  r -= a Ap,
//   z = P r,  p = z + (r.z)_new / (r.z)_old p,   until |r| <= tolerance |b|.
//
// Every vector loop is a parallel loop over rows; dot products are summed per fixed block
// of kDotBlock rows and the partial sums added serially in block order, so the iterates are
// bit-identical at any thread count. The work vectors are sized once (reserve) and reused:
// a solve allocates nothing.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace plume {

class BlockConjugateGradient {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  struct Result {
    int iterations = 0;
    double relative_residual = 0.0;  // |b - A x| / |b|
  };

  // Sizes the work vectors for `unknowns` (a multiple of 3).
  void reserve(Eigen::Index unknowns);

  // Solves A x = b starting from the guess in x, to |b - A x| <= tolerance |b| or
  // max_iterations. block_inverse[i] is the inverse of A's i-th 3x3 diagonal block.
  Result solve(const Matrix& a, const std::vector<Eigen::Matrix3d>& block_inverse, const Eigen::VectorXd& b,
               Eigen::VectorXd& x, double tolerance, int max_iterations);

 private:
  struct Sums {
    double first = 0.0, second = 0.0;
  };
  // fn(begin, end) -> Sums over rows [begin, end), run per fixed block of rows in parallel;
  // the blocks' sums are added in block order.
  template <class Fn>
  Sums reduce(Eigen::Index n, Fn&& fn);

  Eigen::VectorXd r_, z_, p_, q_;
  std::vector<Sums> partial_;
};

}  // namespace plume
