// Block-sparse products and preconditioned conjugate gradient: with block Jacobi it solves
// a symmetric positive definite block system to the tolerance asked (checked with a dense
// product), converges in one iteration when the matrix is block diagonal (the
// preconditioner is then its exact inverse), and gives the same bits at any thread count;
// multigrid does the same in far fewer iterations.
#include "systems/block_conjugate_gradient.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <utility>
#include <vector>

#include "systems/aggregation_multigrid.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

// A spring graph's system as implicit Euler assembles it: m I + c L (x) S with L the
// graph's Laplacian and S a fixed SPD 3x3 block. `edges` lists each neighbour pair once.
BlockSparseMatrix spring_graph_system(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
                                      double mass, double coupling) {
  Eigen::Matrix3d s;
  s << 2.0, 0.3, 0.1, 0.3, 1.5, 0.2, 0.1, 0.2, 1.0;
  std::vector<std::vector<std::uint32_t>> columns(n);
  for (std::uint32_t i = 0; i < n; ++i) columns[i].push_back(i);
  for (auto [i, j] : edges) {
    columns[i].push_back(j);
    columns[j].push_back(i);
  }
  for (auto& c : columns) std::sort(c.begin(), c.end());
  BlockSparseMatrix a;
  a.set_pattern(n, [&](std::size_t i) { return std::span<const std::uint32_t>(columns[i]); });
  const auto block = [&](std::uint32_t i, std::uint32_t j) -> BlockSparseMatrix::Block& {
    const auto first = a.column.begin() + a.row_start[i], last = a.column.begin() + a.row_start[i + 1];
    return a.blocks[static_cast<std::size_t>(std::lower_bound(first, last, j) - a.column.begin())];
  };
  const auto coupled = BlockSparseMatrix::Block::of(coupling * s);
  for (std::uint32_t i = 0; i < n; ++i) block(i, i) = BlockSparseMatrix::Block::of(mass * Eigen::Matrix3d::Identity());
  for (auto [i, j] : edges) {
    block(i, i) += coupled;
    block(j, j) += coupled;
    block(i, j) -= coupled;
    block(j, i) -= coupled;
  }
  return a;
}

BlockSparseMatrix chain_system(std::uint32_t n, double mass, double coupling) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t i = 0; i + 1 < n; ++i) edges.emplace_back(i, i + 1);
  return spring_graph_system(n, edges, mass, coupling);
}

// A side x side sheet with springs to the right and below neighbours, its first row held
// by stiff springs to fixed anchors (a larger mass on the diagonal there).
BlockSparseMatrix sheet_system(std::uint32_t side, double mass, double coupling) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t r = 0; r < side; ++r) {
    for (std::uint32_t c = 0; c < side; ++c) {
      if (c + 1 < side) edges.emplace_back(r * side + c, r * side + c + 1);
      if (r + 1 < side) edges.emplace_back(r * side + c, (r + 1) * side + c);
    }
  }
  BlockSparseMatrix a = spring_graph_system(side * side, edges, mass, coupling);
  for (std::uint32_t c = 0; c < side; ++c) a.blocks[a.diagonal[c]] += BlockSparseMatrix::Block::of(coupling * Eigen::Matrix3d::Identity());
  return a;
}

Eigen::MatrixXd dense(const BlockSparseMatrix& a) {
  const auto n = static_cast<Eigen::Index>(3 * a.rows());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < a.rows(); ++i) {
    for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) {
      d.block<3, 3>(static_cast<Eigen::Index>(3 * i), static_cast<Eigen::Index>(3 * a.column[k])) = a.blocks[k].matrix();
    }
  }
  return d;
}

std::vector<Eigen::Matrix3d> diagonal_inverses(const BlockSparseMatrix& a) {
  std::vector<Eigen::Matrix3d> out(a.rows());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = a.blocks[a.diagonal[i]].matrix().inverse();
  return out;
}

Eigen::VectorXd right_hand_side(Eigen::Index n) {
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) b[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1;
  return b;
}

TEST(BlockSparseMatrix, MultipliesAsTheDenseMatrix) {
  const BlockSparseMatrix a = sheet_system(7, 0.5, 3.0);
  const Eigen::VectorXd x = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  Eigen::VectorXd y(x.size());
  a.multiply(x.data(), y.data());
  EXPECT_LE((y - dense(a) * x).norm(), 1e-12 * y.norm());
}

TEST(BlockConjugateGradient, SolvesAStiffChainToTheTolerance) {
  const BlockSparseMatrix a = chain_system(400, 1e-3, 10.0);  // coupling / mass = 1e4, as in a stiff cloth
  const Eigen::VectorXd b = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
  BlockConjugateGradient cg;
  const std::vector<Eigen::Matrix3d> inverse = diagonal_inverses(a);
  BlockJacobi jacobi(inverse);
  const auto result = cg.solve(a, jacobi, b, x, 1e-8, 5000);
  EXPECT_LT(result.iterations, 5000);
  const double residual = (b - dense(a) * x).norm() / b.norm();
  EXPECT_LE(residual, 1e-8);
  EXPECT_NEAR(result.relative_residual, residual, 1e-9);
}

TEST(BlockConjugateGradient, IsExactInOneIterationOnABlockDiagonalMatrix) {
  const BlockSparseMatrix a = chain_system(50, 2.0, 0.0);
  const Eigen::VectorXd b = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
  BlockConjugateGradient cg;
  const std::vector<Eigen::Matrix3d> inverse = diagonal_inverses(a);
  BlockJacobi jacobi(inverse);
  const auto result = cg.solve(a, jacobi, b, x, 1e-12, 100);
  EXPECT_LE(result.iterations, 1);
  EXPECT_LE((b - dense(a) * x).norm(), 1e-12 * b.norm());
}

TEST(BlockConjugateGradient, GivesTheSameBitsAtAnyThreadCount) {
  const BlockSparseMatrix a = chain_system(2000, 1e-3, 1.0);
  const std::vector<Eigen::Matrix3d> p = diagonal_inverses(a);
  const Eigen::VectorXd b = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  const auto solve = [&](int threads) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    BlockConjugateGradient cg;
    BlockJacobi jacobi(p);
    tbb::task_arena(threads).execute([&] { cg.solve(a, jacobi, b, x, 1e-10, 300); });
    return x;
  };
  const Eigen::VectorXd serial = solve(1);
  for (int threads : {2, 3, 8}) {
    const Eigen::VectorXd x = solve(threads);
    EXPECT_EQ(0, std::memcmp(x.data(), serial.data(), sizeof(double) * static_cast<std::size_t>(x.size())))
        << threads << " threads";
  }
}

// Multigrid preconditioning: on a stiff sheet (smooth error across 1600 particles) it
// reaches the same true residual in a fraction of block Jacobi's iterations, and its
// iterates are the same bits at any thread count.
TEST(AggregationMultigrid, SolvesAStiffSheetInFewerIterationsThanBlockJacobi) {
  const BlockSparseMatrix a = sheet_system(40, 1e-3, 3.0);
  const Eigen::VectorXd b = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  BlockConjugateGradient cg;
  const std::vector<Eigen::Matrix3d> inverse = diagonal_inverses(a);
  BlockJacobi jacobi(inverse);
  Eigen::VectorXd x_jacobi = Eigen::VectorXd::Zero(b.size());
  const auto by_jacobi = cg.solve(a, jacobi, b, x_jacobi, 1e-6, 5000);
  AggregationMultigrid multigrid;
  multigrid.build(a);
  multigrid.update();
  EXPECT_GE(multigrid.levels(), 3u);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
  const auto by_multigrid = cg.solve(a, multigrid, b, x, 1e-6, 5000);
  EXPECT_LE((b - dense(a) * x).norm(), 1e-6 * b.norm());
  EXPECT_LT(3 * by_multigrid.iterations, by_jacobi.iterations)
      << by_multigrid.iterations << " multigrid, " << by_jacobi.iterations << " block Jacobi iterations";
}

// z = M^-1 b on two threads, checking that apply() returns b.z (which conjugate gradient
// takes from the preconditioner's last pass instead of a pass of its own).
Eigen::VectorXd preconditioned(BlockPreconditioner& m, const Eigen::VectorXd& b) {
  Eigen::VectorXd z(b.size());
  double bz = 0.0;
  tbb::task_arena(2).execute([&] { PassTeam::run([&](PassTeam& team) { bz = m.apply(b.data(), z.data(), team); }); });
  EXPECT_GT(bz, 0.0);
  EXPECT_NEAR(bz, b.dot(z), 1e-12 * b.dot(z)) << "apply returns r.z";
  return z;
}

TEST(AggregationMultigrid, ReturnsTheDotOfItsInputAndOutput) {
  const BlockSparseMatrix a = sheet_system(40, 1e-3, 3.0);
  const Eigen::VectorXd b = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  AggregationMultigrid multigrid;
  multigrid.build(a);
  multigrid.update();
  ASSERT_GE(multigrid.levels(), 3u);
  preconditioned(multigrid, b);
  const std::vector<Eigen::Matrix3d> inverse = diagonal_inverses(a);
  BlockJacobi jacobi(inverse);
  preconditioned(jacobi, b);
}

TEST(AggregationMultigrid, IsExactOnASystemSmallEnoughToFactorise) {
  const BlockSparseMatrix a = sheet_system(5, 1e-3, 3.0);
  const Eigen::VectorXd b = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  AggregationMultigrid multigrid;
  multigrid.build(a);
  multigrid.update();
  EXPECT_EQ(multigrid.levels(), 1u);
  const Eigen::VectorXd x = preconditioned(multigrid, b);
  EXPECT_LE((b - dense(a) * x).norm(), 1e-10 * b.norm());
}

TEST(AggregationMultigrid, GivesTheSameBitsAtAnyThreadCount) {
  const BlockSparseMatrix a = sheet_system(40, 1e-3, 3.0);
  const Eigen::VectorXd b = right_hand_side(static_cast<Eigen::Index>(3 * a.rows()));
  const auto solve = [&](int threads) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    BlockConjugateGradient cg;
    AggregationMultigrid multigrid;
    tbb::task_arena(threads).execute([&] {
      multigrid.build(a);
      multigrid.update();
      cg.solve(a, multigrid, b, x, 1e-10, 300);
    });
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
