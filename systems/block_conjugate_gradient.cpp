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

BlockConjugateGradient::Result BlockConjugateGradient::solve(const Matrix& a,
                                                             const std::vector<Eigen::Matrix3d>& block_inverse,
                                                             const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                                             double tolerance, int max_iterations) {
  const Eigen::Index n = b.size();
  if (r_.size() != n) reserve(n);
  const double* values = a.valuePtr();
  const auto* columns = a.innerIndexPtr();
  const auto* outer = a.outerIndexPtr();
  const auto row_times = [&](Eigen::Index row, const Eigen::VectorXd& v) {
    double sum = 0.0;
    for (auto k = outer[row]; k < outer[row + 1]; ++k) sum += values[k] * v[columns[k]];
    return sum;
  };
  // x += scale p and r -= scale q (or r = b - q when starting), then z = P r; returns r.r
  // and r.z.
  const auto update_residual = [&](double scale, bool start) {
    return reduce(n, [&, scale, start](Eigen::Index begin, Eigen::Index end) {
      Sums s;
      for (Eigen::Index row = begin; row < end; row += 3) {
        if (start) {
          r_.segment<3>(row) = b.segment<3>(row) - q_.segment<3>(row);
        } else {
          x.segment<3>(row) += scale * p_.segment<3>(row);
          r_.segment<3>(row) -= scale * q_.segment<3>(row);
        }
        z_.segment<3>(row) = block_inverse[static_cast<std::size_t>(row / 3)] * r_.segment<3>(row);
        s.first += r_.segment<3>(row).squaredNorm();
        s.second += r_.segment<3>(row).dot(z_.segment<3>(row));
      }
      return s;
    });
  };

  const double b_norm = std::sqrt(reduce(n, [&](Eigen::Index begin, Eigen::Index end) {
                                    return Sums{b.segment(begin, end - begin).squaredNorm(), 0.0};
                                  }).first);
  if (b_norm == 0.0) {
    x.setZero();
    return {0, 0.0};
  }
  // q = A x for the starting residual.
  parallel_blocks(static_cast<std::size_t>(n), kRowGrain, [&](std::size_t begin, std::size_t end) {
    for (auto row = static_cast<Eigen::Index>(begin); row < static_cast<Eigen::Index>(end); ++row) {
      q_[row] = row_times(row, x);
    }
  });
  Sums s = update_residual(0.0, true);
  p_ = z_;
  const double threshold = tolerance * b_norm;
  int iteration = 0;
  while (iteration < max_iterations && std::sqrt(s.first) > threshold) {
    const double pq = reduce(n, [&](Eigen::Index begin, Eigen::Index end) {
                        Sums t;
                        for (Eigen::Index row = begin; row < end; ++row) {
                          q_[row] = row_times(row, p_);
                          t.first += p_[row] * q_[row];
                        }
                        return t;
                      }).first;
    const Sums next = update_residual(s.second / pq, false);
    const double beta = next.second / s.second;
    s = next;
    parallel_blocks(static_cast<std::size_t>(n), kRowGrain, [&](std::size_t begin, std::size_t end) {
      const auto i = static_cast<Eigen::Index>(begin), m = static_cast<Eigen::Index>(end - begin);
      p_.segment(i, m) = z_.segment(i, m) + beta * p_.segment(i, m);
    });
    ++iteration;
  }
  return {iteration, std::sqrt(s.first) / b_norm};
}

}  // namespace plume
