#include "systems/block_conjugate_gradient.hpp"

#include <algorithm>
#include <cmath>

#include "core/pass_team.hpp"

namespace plume {
namespace {

// Rows per reduction block: 256 particles. A block is a few microseconds of work, the unit a
// team's thread claims, and the block boundaries, not the threads, fix the order of every
// sum.
constexpr Eigen::Index kDotBlock = 3 * 256;

Eigen::Index blocks_of(Eigen::Index n) { return (n + kDotBlock - 1) / kDotBlock; }

}  // namespace

void BlockConjugateGradient::reserve(Eigen::Index unknowns) {
  for (Eigen::VectorXd* v : {&r_, &z_, &p_, &q_}) v->setZero(unknowns);
  partial_.assign(static_cast<std::size_t>(blocks_of(unknowns)), 0.0);
}

BlockConjugateGradient::Result BlockConjugateGradient::solve(const BlockSparseMatrix& a, BlockPreconditioner& m,
                                                             const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                                             double tolerance, int max_iterations) {
  if (r_.size() != b.size()) reserve(b.size());
  Result result;
  // A system of one reduction block (up to 256 particles) is solved on the calling thread.
  PassTeam::run([&](PassTeam& team) { result = iterate(team, a, m, b, x, tolerance, max_iterations); },
                blocks_of(b.size()) > 1 ? PassTeam::kMaxThreads : 1);
  return result;
}

BlockConjugateGradient::Result BlockConjugateGradient::iterate(PassTeam& team, const BlockSparseMatrix& a,
                                                               BlockPreconditioner& m, const Eigen::VectorXd& b,
                                                               Eigen::VectorXd& x, double tolerance, int max_iterations) {
  const Eigen::Index n = b.size();
  // fn(begin, end) -> a sum over rows [begin, end), per fixed block of kDotBlock rows.
  const auto reduce = [&](auto&& fn) {
    return team.sum(static_cast<std::size_t>(n), static_cast<std::size_t>(kDotBlock), partial_,
                    [&](std::size_t begin, std::size_t end) {
                      return fn(static_cast<Eigen::Index>(begin), static_cast<Eigen::Index>(end));
                    });
  };
  const auto dot = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    return reduce([&](Eigen::Index begin, Eigen::Index end) {
             return u.segment(begin, end - begin).dot(v.segment(begin, end - begin));
           });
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
  double rr = reduce([&](Eigen::Index begin, Eigen::Index end) {
                product(begin, end, x);
                const auto i = begin, k = end - begin;
                r_.segment(i, k) = b.segment(i, k) - q_.segment(i, k);
                return r_.segment(i, k).squaredNorm();
              });
  double rz = m.apply(r_.data(), z_.data(), team);
  p_ = z_;
  const double threshold = tolerance * b_norm;
  int iteration = 0;
  while (iteration < max_iterations && std::sqrt(rr) > threshold) {
    const double pq = reduce([&](Eigen::Index begin, Eigen::Index end) {
                        product(begin, end, p_);
                        return p_.segment(begin, end - begin).dot(q_.segment(begin, end - begin));
                      });
    const double alpha = rz / pq;
    rr = reduce([&, alpha](Eigen::Index begin, Eigen::Index end) {
           const auto i = begin, k = end - begin;
           x.segment(i, k) += alpha * p_.segment(i, k);
           r_.segment(i, k) -= alpha * q_.segment(i, k);
           return r_.segment(i, k).squaredNorm();
         });
    ++iteration;
    if (std::sqrt(rr) <= threshold) break;
    const double rz_next = m.apply(r_.data(), z_.data(), team);
    const double beta = rz_next / rz;
    rz = rz_next;
    team.pass(static_cast<std::size_t>(n), static_cast<std::size_t>(kDotBlock), [&](std::size_t begin, std::size_t end) {
      const auto i = static_cast<Eigen::Index>(begin), k = static_cast<Eigen::Index>(end - begin);
      p_.segment(i, k) = z_.segment(i, k) + beta * p_.segment(i, k);
    });
  }
  return {iteration, std::sqrt(rr) / b_norm};
}

}  // namespace plume
