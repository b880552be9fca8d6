#include "systems/block_conjugate_gradient.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"

namespace plume {
namespace {

// Rows per reduction block: 256 particles. A block is a few microseconds of work, and the
// block boundaries, not the threads, fix the order of every sum.
constexpr Eigen::Index kDotBlock = 3 * 256;
// Reduction blocks a task: ~60 us of a sparse product each, so a system of up to 1024
// particles runs on the calling thread (its passes are too short to pay for forking, and
// an iteration has four), and a 64 x 64 cloth splits four ways.
constexpr std::size_t kBlocksPerTask = 4;
constexpr auto kRowGrain = static_cast<std::size_t>(kBlocksPerTask * kDotBlock);

Eigen::Index blocks_of(Eigen::Index n) { return (n + kDotBlock - 1) / kDotBlock; }

}  // namespace

void BlockConjugateGradient::reserve(Eigen::Index unknowns) {
  for (Eigen::VectorXd* v : {&r_, &z_, &p_, &q_}) v->setZero(unknowns);
  partial_.assign(static_cast<std::size_t>(blocks_of(unknowns)), Sums{});
}

template <class Fn>
BlockConjugateGradient::Sums BlockConjugateGradient::reduce(Eigen::Index n, Fn&& fn) {
  const auto blocks = static_cast<std::size_t>(blocks_of(n));
  // Each reduction block is its own serial sum, whichever task runs it.
  parallel_blocks(blocks, kBlocksPerTask, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      const auto begin = static_cast<Eigen::Index>(k) * kDotBlock;
      partial_[k] = fn(begin, std::min(n, begin + kDotBlock));
    }
  });
  Sums total;
  for (std::size_t k = 0; k < blocks; ++k) {
    total.first += partial_[k].first;
    total.second += partial_[k].second;
  }
  return total;
}

BlockConjugateGradient::Result BlockConjugateGradient::solve(const BlockSparseMatrix& a, BlockPreconditioner& m,
                                                             const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                                             double tolerance, int max_iterations) {
  const Eigen::Index n = b.size();
  if (r_.size() != n) reserve(n);
  const auto dot = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    return reduce(n, [&](Eigen::Index begin, Eigen::Index end) {
             return Sums{u.segment(begin, end - begin).dot(v.segment(begin, end - begin)), 0.0};
           }).first;
  };
  // Rows [begin, end) of q = A v, in whole blocks (kDotBlock is a multiple of 3).
  const auto product = [&](Eigen::Index begin, Eigen::Index end, const Eigen::VectorXd& v) {
    for (Eigen::Index row = begin; row < end; row += 3) {
      q_.segment<3>(row) = a.row_times(static_cast<std::size_t>(row / 3), v.data());
    }
  };

  const double b_norm = std::sqrt(dot(b, b));
  if (b_norm == 0.0) {
    x.setZero();
    return {0, 0.0};
  }
  double rr = reduce(n, [&](Eigen::Index begin, Eigen::Index end) {
                product(begin, end, x);
                const auto i = begin, k = end - begin;
                r_.segment(i, k) = b.segment(i, k) - q_.segment(i, k);
                return Sums{r_.segment(i, k).squaredNorm(), 0.0};
              }).first;
  m.apply(r_.data(), z_.data());
  double rz = dot(r_, z_);
  p_ = z_;
  const double threshold = tolerance * b_norm;
  int iteration = 0;
  while (iteration < max_iterations && std::sqrt(rr) > threshold) {
    const double pq = reduce(n, [&](Eigen::Index begin, Eigen::Index end) {
                        product(begin, end, p_);
                        return Sums{p_.segment(begin, end - begin).dot(q_.segment(begin, end - begin)), 0.0};
                      }).first;
    const double alpha = rz / pq;
    rr = reduce(n, [&, alpha](Eigen::Index begin, Eigen::Index end) {
           const auto i = begin, k = end - begin;
           x.segment(i, k) += alpha * p_.segment(i, k);
           r_.segment(i, k) -= alpha * q_.segment(i, k);
           return Sums{r_.segment(i, k).squaredNorm(), 0.0};
         }).first;
    ++iteration;
    if (std::sqrt(rr) <= threshold) break;
    m.apply(r_.data(), z_.data());
    const double rz_next = dot(r_, z_);
    const double beta = rz_next / rz;
    rz = rz_next;
    parallel_blocks(static_cast<std::size_t>(n), kRowGrain, [&](std::size_t begin, std::size_t end) {
      const auto i = static_cast<Eigen::Index>(begin), k = static_cast<Eigen::Index>(end - begin);
      p_.segment(i, k) = z_.segment(i, k) + beta * p_.segment(i, k);
    });
  }
  return {iteration, std::sqrt(rr) / b_norm};
}

}  // namespace plume
