// Block-Jacobi conjugate gradient: it solves a symmetric positive definite block system to
// the tolerance asked (checked with Eigen's own product), converges in one iteration when
// the matrix is block diagonal (the preconditioner is then its exact inverse), and gives
// the same bits at any thread count.
#include "systems/block_conjugate_gradient.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <Eigen/LU>
#include <cstring>
#include <vector>

namespace plume {
namespace {

using Matrix = BlockConjugateGradient::Matrix;

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

// A 1-D chain of n particles joined by springs, as implicit Euler assembles it:
// m I + c L (x) S with L the chain's Laplacian and S a fixed SPD 3x3 block.
Matrix chain_system(int n, double mass, double coupling) {
  Eigen::Matrix3d s;
  s << 2.0, 0.3, 0.1, 0.3, 1.5, 0.2, 0.1, 0.2, 1.0;
  std::vector<Eigen::Triplet<double>> t;
  const auto add = [&](int i, int j, const Eigen::Matrix3d& b) {
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) t.emplace_back(3 * i + a, 3 * j + c, b(a, c));
    }
  };
  for (int i = 0; i < n; ++i) {
    const int degree = (i > 0) + (i + 1 < n);
    add(i, i, mass * Eigen::Matrix3d::Identity() + coupling * degree * s);
    if (i > 0) add(i, i - 1, -coupling * s);
    if (i + 1 < n) add(i, i + 1, -coupling * s);
  }
  Matrix a(3 * n, 3 * n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

std::vector<Eigen::Matrix3d> diagonal_inverses(const Matrix& a) {
  std::vector<Eigen::Matrix3d> out(static_cast<std::size_t>(a.rows() / 3));
  const Eigen::MatrixXd dense = Eigen::MatrixXd(a);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(3 * i);
    out[i] = dense.block<3, 3>(k, k).inverse();
  }
  return out;
}

Eigen::VectorXd right_hand_side(Eigen::Index n) {
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) b[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1;
  return b;
}

TEST(BlockConjugateGradient, SolvesAStiffChainToTheTolerance) {
  const Matrix a = chain_system(400, 1e-3, 10.0);  // coupling / mass = 1e4, as in a stiff cloth
  const Eigen::VectorXd b = right_hand_side(a.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  BlockConjugateGradient cg;
  const auto result = cg.solve(a, diagonal_inverses(a), b, x, 1e-8, 5000);
  EXPECT_LT(result.iterations, 5000);
  const double residual = (b - a * x).norm() / b.norm();
  EXPECT_LE(residual, 1e-8);
  EXPECT_NEAR(result.relative_residual, residual, 1e-9);
}

TEST(BlockConjugateGradient, IsExactInOneIterationOnABlockDiagonalMatrix) {
  const Matrix a = chain_system(50, 2.0, 0.0);
  const Eigen::VectorXd b = right_hand_side(a.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  BlockConjugateGradient cg;
  const auto result = cg.solve(a, diagonal_inverses(a), b, x, 1e-12, 100);
  EXPECT_LE(result.iterations, 1);
  EXPECT_LE((b - a * x).norm(), 1e-12 * b.norm());
}

TEST(BlockConjugateGradient, GivesTheSameBitsAtAnyThreadCount) {
  const Matrix a = chain_system(2000, 1e-3, 1.0);
  const std::vector<Eigen::Matrix3d> p = diagonal_inverses(a);
  const Eigen::VectorXd b = right_hand_side(a.rows());
  const auto solve = [&](int threads) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
    BlockConjugateGradient cg;
    tbb::task_arena(threads).execute([&] { cg.solve(a, p, b, x, 1e-10, 300); });
    return x;
  };
  const Eigen::VectorXd serial = solve(1);
  for (int threads : {2, 3, 8}) {
    const Eigen::VectorXd x = solve(threads);
    EXPECT_EQ(0, std::memcmp(x.data(), serial.data(), sizeof(double) * static_cast<std::size_t>(x.size())))
        << threads << " threads";
  }
}

}  // namespace
}  // namespace plume
