#pragma once
// A preconditioner for the conjugate gradient on a block system: z = M^-1 r for a fixed
// symmetric positive definite M that approximates A. Block Jacobi (M = A's 3x3 diagonal
// blocks) undoes each particle's own coupling across x, y and z; aggregation multigrid
// (systems/aggregation_multigrid.hpp) also removes the smooth, cloth-wide error that block
// Jacobi leaves to hundreds of iterations.
#include <Eigen/Core>

#include <cstddef>
#include <vector>

#include "core/pass_team.hpp"

namespace plume {

class BlockPreconditioner {
 public:
  virtual ~BlockPreconditioner() = default;
  // z = M^-1 r over 3 * rows values; writes every z, reads no z, and returns r.z (which
  // conjugate gradient needs next), summed in the pass that writes z: per fixed block of rows,
  // the blocks' sums added in block order, so the same bits at any thread count. Its parallel
  // passes run in the team of the solve that calls it.
  virtual double apply(const double* r, double* z, PassTeam& team) = 0;
};

class BlockJacobi final : public BlockPreconditioner {
 public:
  // inverse[i] is the inverse of A's i-th diagonal block; it must outlive the use.
  explicit BlockJacobi(const std::vector<Eigen::Matrix3d>& inverse)
      : inverse_(inverse), partial_((inverse.size() + kRowBlock - 1) / kRowBlock) {}

  double apply(const double* r, double* z, PassTeam& team) override {
    return team.sum(inverse_.size(), kRowBlock, partial_, [&](std::size_t begin, std::size_t end) {
      double rz = 0.0;
      for (std::size_t i = begin; i < end; ++i) {
        const Eigen::Map<const Eigen::Vector3d> ri(r + 3 * i);
        const Eigen::Vector3d zi = inverse_[i] * ri;
        Eigen::Map<Eigen::Vector3d>(z + 3 * i) = zi;
        rz += ri.dot(zi);
      }
      return rz;
    });
  }

 private:
  // A block of rows is ~1 us of 3x3 products.
  static constexpr std::size_t kRowBlock = 1024;
  const std::vector<Eigen::Matrix3d>& inverse_;
  std::vector<double> partial_;  // r.z of each block of rows
};

}  // namespace plume
