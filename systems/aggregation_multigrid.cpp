#include "systems/aggregation_multigrid.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <span>

#include "core/parallel.hpp"

namespace plume {
namespace {

using Vec3Map = Eigen::Map<Eigen::Vector3d>;
using ConstVec3Map = Eigen::Map<const Eigen::Vector3d>;

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// The last level is factorised densely each step: 48 block rows are a 144 x 144 matrix,
// ~1e6 flops to factor. A cloth's first aggregates are a particle and its four stretch
// neighbours, the coarser ones about ten rows, so 64 x 64 particles take three coarser
// levels to get there.
constexpr std::size_t kCoarsestRows = 48;
constexpr std::size_t kMaxLevels = 10;
// Block Jacobi smoothing weight: below 2 / lambda_max(D^-1 A) (at most about 2 for a spring
// mesh's matrix), so the smoother contracts every error in the A-norm and the V-cycle stays
// positive definite; of 0.4 to 1.0, 0.8 took the fewest iterations on the W4 cloth.
constexpr double kSmoothing = 0.8;
// Unsmoothed aggregation's piecewise-constant coarse velocities fit smooth error only in
// steps, so the coarse correction falls short of the error it aims at; lengthening it by
// 1.5 (below 2, where the two-level cycle would stop contracting) cut the 64 x 64 cloth's
// iterations from 44 to 36 a step (29 to 25 with the W-cycle).
constexpr double kCoarseScale = 1.5;
// Block rows a task, as in the block-sparse product: ~50 us of work.
constexpr std::size_t kRowGrain = 512;
// Aggregates a task in the Galerkin sum and the restriction: ~a dozen rows each.
constexpr std::size_t kAggregateGrain = 48;

}  // namespace

void AggregationMultigrid::build(const BlockSparseMatrix& fine, std::vector<std::uint8_t> strong) {
  levels_.clear();
  levels_.reserve(kMaxLevels);  // the levels point at their own matrices: they must not move
  levels_.emplace_back();
  levels_[0].matrix = &fine;
  levels_[0].strong = std::move(strong);
  while (levels_.back().matrix->rows() > kCoarsestRows && levels_.size() < kMaxLevels) {
    Level next;
    coarsen(levels_.back(), next);
    if (next.own.rows() * 5 > levels_.back().matrix->rows() * 4) break;  // no longer coarsening: stop here
    levels_.push_back(std::move(next));
    levels_.back().matrix = &levels_.back().own;
  }
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& level = levels_[k];
    const auto n = static_cast<Eigen::Index>(3 * level.matrix->rows());
    level.inverse_diagonal.assign(level.matrix->rows(), Eigen::Matrix3d::Identity());
    level.r.setZero(n);
    level.z.setZero(n);
    level.w.setZero(n);
    level.r_first.setZero(n);
    level.z_first.setZero(n);
    if (k + 1 == levels_.size()) {
      level.aggregate_of.clear();
      coarsest_.setZero(n, n);
      // Factors the identity once, so the factor's storage is sized and its state set
      // before any step (Eigen's LLT(n) leaves its status unset).
      coarsest_factor_.compute(Eigen::MatrixXd::Identity(n, n));
    }
  }
}

// Greedy aggregation of the level's rows by the matrix graph, then the next level's pattern
// (an aggregate couples the aggregates of its members' neighbours) and each block's place in it.
void AggregationMultigrid::coarsen(Level& level, Level& next) {
  const BlockSparseMatrix& a = *level.matrix;
  const std::size_t n = a.rows();
  std::vector<std::uint32_t>& aggregate_of = level.aggregate_of;
  aggregate_of.assign(n, kNone);
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto strong = [&](std::uint32_t k) { return level.strong.empty() || level.strong[k] != 0 || a.column[k] == i; };
    bool free = true;
    for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1] && free; ++k) {
      free = !strong(k) || aggregate_of[a.column[k]] == kNone;
    }
    if (free) {
      for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) {
        if (strong(k)) aggregate_of[a.column[k]] = count;
      }
      ++count;
    }
  }
  // Every row left over has a neighbour aggregated above (or it would have started one).
  const std::vector<std::uint32_t> first_pass = aggregate_of;
  for (std::size_t i = 0; i < n; ++i) {
    if (aggregate_of[i] != kNone) continue;
    for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) {
      if (first_pass[a.column[k]] != kNone && (level.strong.empty() || level.strong[k] != 0)) {
        aggregate_of[i] = first_pass[a.column[k]];
        break;
      }
    }
    if (aggregate_of[i] == kNone) aggregate_of[i] = count++;  // only weakly coupled: its own aggregate
  }

  level.member_start.assign(count + 1, 0);
  for (std::uint32_t g : aggregate_of) ++level.member_start[g + 1];
  for (std::uint32_t g = 0; g < count; ++g) level.member_start[g + 1] += level.member_start[g];
  level.members.assign(n, 0);
  std::vector<std::uint32_t> fill(level.member_start.begin(), level.member_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) level.members[fill[aggregate_of[i]]++] = static_cast<std::uint32_t>(i);

  std::vector<std::vector<std::uint32_t>> columns(count);
  for (std::uint32_t g = 0; g < count; ++g) {
    for (std::uint32_t m = level.member_start[g]; m < level.member_start[g + 1]; ++m) {
      const std::uint32_t i = level.members[m];
      for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) columns[g].push_back(aggregate_of[a.column[k]]);
    }
    std::sort(columns[g].begin(), columns[g].end());
    columns[g].erase(std::unique(columns[g].begin(), columns[g].end()), columns[g].end());
  }
  next.own.set_pattern(count, [&](std::size_t g) { return std::span<const std::uint32_t>(columns[g]); });

  level.coarse_block.assign(a.column.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t g = aggregate_of[i];
    const auto* first = next.own.column.data() + next.own.row_start[g];
    const auto* last = next.own.column.data() + next.own.row_start[g + 1];
    for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) {
      level.coarse_block[k] = static_cast<std::uint32_t>(std::lower_bound(first, last, aggregate_of[a.column[k]]) -
                                                         next.own.column.data());
    }
  }
}

// A_c = P^T A P: each aggregate's row of blocks sums its members' blocks, in member order.
void AggregationMultigrid::galerkin(const Level& level, Level& next) {
  const BlockSparseMatrix& a = *level.matrix;
  BlockSparseMatrix& c = next.own;
  parallel_blocks(c.rows(), kAggregateGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t g = begin; g < end; ++g) {
      for (std::uint32_t k = c.row_start[g]; k < c.row_start[g + 1]; ++k) c.blocks[k].setZero();
      for (std::uint32_t m = level.member_start[g]; m < level.member_start[g + 1]; ++m) {
        const std::uint32_t i = level.members[m];
        for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) c.blocks[level.coarse_block[k]] += a.blocks[k];
      }
    }
  });
}

void AggregationMultigrid::update() {
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& level = levels_[k];
    if (k + 1 < levels_.size()) galerkin(level, levels_[k + 1]);
  }
  for (std::size_t k = 0; k + 1 < levels_.size(); ++k) {
    Level& level = levels_[k];
    const BlockSparseMatrix& a = *level.matrix;
    parallel_blocks(a.rows(), kRowGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) level.inverse_diagonal[i] = a.blocks[a.diagonal[i]].inverse();
    });
  }
  if (levels_.empty()) return;
  const BlockSparseMatrix& last = *levels_.back().matrix;
  for (std::size_t i = 0; i < last.rows(); ++i) {
    for (std::uint32_t k = last.row_start[i]; k < last.row_start[i + 1]; ++k) {
      coarsest_.block<3, 3>(static_cast<Eigen::Index>(3 * i), static_cast<Eigen::Index>(3 * last.column[k])) = last.blocks[k];
    }
  }
  coarsest_factor_.compute(coarsest_);
}

void AggregationMultigrid::apply(const double* r, double* z) {
  if (levels_.empty()) return;
  Level& top = levels_[0];
  std::copy(r, r + top.r.size(), top.r.data());
  cycle(0);
  std::copy(top.z.data(), top.z.data() + top.z.size(), z);
}

// The V-cycle from level k down, for level k's r into its z.
void AggregationMultigrid::cycle(std::size_t k) {
  Level& level = levels_[k];
  const BlockSparseMatrix& a = *level.matrix;
  if (k + 1 == levels_.size()) {
    level.z = level.r;
    coarsest_factor_.solveInPlace(level.z);
    return;
  }
  Level& next = levels_[k + 1];
  const double* r = level.r.data();
  double* w = level.w.data();
  // Pre-smoothing from zero: w = s D^-1 r.
  parallel_blocks(a.rows(), kRowGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) Vec3Map(w + 3 * i) = kSmoothing * (level.inverse_diagonal[i] * ConstVec3Map(r + 3 * i));
  });
  // Restriction of the residual: r_c = P^T (r - A w).
  parallel_blocks(next.matrix->rows(), kAggregateGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t g = begin; g < end; ++g) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t m = level.member_start[g]; m < level.member_start[g + 1]; ++m) {
        const std::uint32_t i = level.members[m];
        sum += ConstVec3Map(r + 3 * i) - a.row_times(i, w);
      }
      next.r.segment<3>(static_cast<Eigen::Index>(3 * g)) = sum;
    }
  });
  cycle(k + 1);
  if (k + 2 < levels_.size()) {
    // W-cycle: a second cycle on the next level's residual, z_c += B (r_c - A_c z_c). The
    // coarse levels are a fifth of the work and less, and their second pass took the W4
    // cloth from 36 to 25 iterations a step.
    const BlockSparseMatrix& c = *next.matrix;
    next.r_first = next.r;
    next.z_first = next.z;
    parallel_blocks(c.rows(), kRowGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        next.r.segment<3>(static_cast<Eigen::Index>(3 * i)) =
            next.r_first.segment<3>(static_cast<Eigen::Index>(3 * i)) - c.row_times(i, next.z_first.data());
      }
    });
    cycle(k + 1);
    next.z += next.z_first;
  }
  // Prolongation, in place (each row reads only its own aggregate): u = w + s P z_c.
  const double* coarse = next.z.data();
  parallel_blocks(a.rows(), kRowGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      Vec3Map(w + 3 * i) += kCoarseScale * ConstVec3Map(coarse + 3 * std::size_t{level.aggregate_of[i]});
    }
  });
  // Post-smoothing: z = u + s D^-1 (r - A u).
  double* z = level.z.data();
  parallel_blocks(a.rows(), kRowGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      Vec3Map(z + 3 * i) = ConstVec3Map(w + 3 * i) +
                           kSmoothing * (level.inverse_diagonal[i] * (ConstVec3Map(r + 3 * i) - a.row_times(i, w)));
    }
  });
}

}  // namespace plume
