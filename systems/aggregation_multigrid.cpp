#include "systems/aggregation_multigrid.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <span>

#include "core/parallel.hpp"

namespace plume {
namespace {

using Row = FloatBlockMatrix::Row;
using Block = FloatBlockMatrix::Block;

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
constexpr float kSmoothing = 0.8f;
// Unsmoothed aggregation's piecewise-constant coarse velocities fit smooth error only in
// steps, so the coarse correction falls short of the error it aims at; lengthening it by
// 1.5 (below 2, where the two-level cycle would stop contracting) cut the 64 x 64 cloth's
// iterations from 44 to 36 a step (29 to 25 with the W-cycle).
constexpr float kCoarseScale = 1.5f;
// Block rows a task when the levels are refreshed, as in the block-sparse product: ~50 us of
// work.
constexpr std::size_t kRowGrain = 512;
// Aggregates a task in the Galerkin sum: ~a dozen rows each.
constexpr std::size_t kAggregateGrain = 48;
// A cycle's passes run in the solve's team, in blocks of ~3 us: 128 block rows (a 64 x 64
// cloth's finest level is 32 blocks, its second level 7), or 32 aggregates.
constexpr std::size_t kCycleRows = 128;
constexpr std::size_t kCycleAggregates = 32;

}  // namespace

void AggregationMultigrid::build(const BlockSparseMatrix& fine, std::vector<std::uint8_t> strong) {
  fine_ = &fine;
  levels_.clear();
  levels_.emplace_back();
  levels_[0].matrix.set_pattern(fine);
  levels_[0].strong = std::move(strong);
  while (levels_.back().matrix.rows() > kCoarsestRows && levels_.size() < kMaxLevels) {
    Level next;
    coarsen(levels_.back(), next);
    if (next.matrix.rows() * 5 > levels_.back().matrix.rows() * 4) break;  // no longer coarsening: stop here
    levels_.push_back(std::move(next));
  }
  partial_.assign((fine.rows() + kCycleRows - 1) / kCycleRows, 0.0);
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& level = levels_[k];
    const std::size_t rows = level.matrix.rows();
    level.inverse_diagonal.assign(rows, Block::of(Eigen::Matrix3d::Identity()));
    level.r.assign(rows, Row::Zero());
    level.w.assign(rows, Row::Zero());
    // The finest level writes its correction to the caller's doubles; only the levels between
    // it and the coarsest are visited twice in a W-cycle.
    const bool finest = k == 0, coarsest = k + 1 == levels_.size();
    level.z.assign(finest ? 0 : rows, Row::Zero());
    level.r_second.assign(finest || coarsest ? 0 : rows, Row::Zero());
    level.z_second.assign(finest || coarsest ? 0 : rows, Row::Zero());
    if (k + 1 == levels_.size()) {
      level.aggregate_of.clear();
      const auto n = static_cast<Eigen::Index>(3 * rows);
      coarsest_.setZero(n, n);
      coarsest_solution_.setZero(n);
      // Factors the identity once, so the factor's storage is sized and its state set
      // before any step (Eigen's LLT(n) leaves its status unset).
      coarsest_factor_.compute(Eigen::MatrixXd::Identity(n, n));
    }
  }
}

// Greedy aggregation of the level's rows by the matrix graph, then the next level's pattern
// (an aggregate couples the aggregates of its members' neighbours) and each block's place in it.
void AggregationMultigrid::coarsen(Level& level, Level& next) {
  const FloatBlockMatrix& a = level.matrix;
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
  next.matrix.set_pattern(count, [&](std::size_t g) { return std::span<const std::uint32_t>(columns[g]); });

  level.coarse_block.assign(a.column.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t g = aggregate_of[i];
    const auto* first = next.matrix.column.data() + next.matrix.row_start[g];
    const auto* last = next.matrix.column.data() + next.matrix.row_start[g + 1];
    for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) {
      level.coarse_block[k] = static_cast<std::uint32_t>(std::lower_bound(first, last, aggregate_of[a.column[k]]) -
                                                         next.matrix.column.data());
    }
  }
}

// A_c = P^T A P: each aggregate's row of blocks sums its members' blocks, in member order.
void AggregationMultigrid::galerkin(const Level& level, Level& next) {
  const FloatBlockMatrix& a = level.matrix;
  FloatBlockMatrix& c = next.matrix;
  parallel_blocks(c.rows(), kAggregateGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t g = begin; g < end; ++g) {
      for (std::uint32_t k = c.row_start[g]; k < c.row_start[g + 1]; ++k) c.blocks[k] = Block{};
      for (std::uint32_t m = level.member_start[g]; m < level.member_start[g + 1]; ++m) {
        const std::uint32_t i = level.members[m];
        for (std::uint32_t k = a.row_start[i]; k < a.row_start[i + 1]; ++k) c.blocks[level.coarse_block[k]] += a.blocks[k];
      }
    }
  });
}

void AggregationMultigrid::update() {
  if (levels_.empty()) return;
  parallel_blocks(fine_->rows(), kRowGrain, [&](std::size_t begin, std::size_t end) { update_fine_rows(begin, end); });
  update_coarse_levels();
}

// The fine rows' blocks in single precision and their diagonal blocks' inverses (inverted
// in double).
void AggregationMultigrid::update_fine_rows(std::size_t begin, std::size_t end) {
  const BlockSparseMatrix& fine = *fine_;
  Level& top = levels_[0];
  for (std::uint32_t k = fine.row_start[begin]; k < fine.row_start[end]; ++k) top.matrix.blocks[k] = Block::of(fine.blocks[k]);
  for (std::size_t i = begin; i < end; ++i) top.inverse_diagonal[i] = Block::of(fine.blocks[fine.diagonal[i]].matrix().inverse());
}

// Each coarser level's sums of the finer one's blocks, their inverse diagonal blocks and
// the coarsest level's dense factor.
void AggregationMultigrid::update_coarse_levels() {
  const BlockSparseMatrix& fine = *fine_;
  for (std::size_t k = 0; k + 1 < levels_.size(); ++k) galerkin(levels_[k], levels_[k + 1]);
  for (std::size_t k = 1; k + 1 < levels_.size(); ++k) {
    Level& level = levels_[k];
    const FloatBlockMatrix& a = level.matrix;
    parallel_blocks(a.rows(), kRowGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        level.inverse_diagonal[i] = Block::of(a.blocks[a.diagonal[i]].matrix().inverse());
      }
    });
  }
  // The last level's dense matrix: from the double blocks when it is the fine level itself.
  const FloatBlockMatrix& last = levels_.back().matrix;
  for (std::size_t i = 0; i < last.rows(); ++i) {
    for (std::uint32_t k = last.row_start[i]; k < last.row_start[i + 1]; ++k) {
      coarsest_.block<3, 3>(static_cast<Eigen::Index>(3 * i), static_cast<Eigen::Index>(3 * last.column[k])) =
          levels_.size() == 1 ? fine.blocks[k].matrix() : last.blocks[k].matrix();
    }
  }
  coarsest_factor_.compute(coarsest_);
}

double AggregationMultigrid::apply(const double* r, double* z, PassTeam& team) {
  if (levels_.empty()) return 0.0;
  const auto n = static_cast<Eigen::Index>(3 * levels_[0].matrix.rows());
  if (levels_.size() == 1) {
    Eigen::Map<Eigen::VectorXd>(z, n) = coarsest_factor_.solve(Eigen::Map<const Eigen::VectorXd>(r, n));
    return Eigen::Map<const Eigen::VectorXd>(r, n).dot(Eigen::Map<const Eigen::VectorXd>(z, n));
  }
  return cycle(0, team, false, r, z);
}

// z = A^-1 r on the last level, by its dense factor in double.
void AggregationMultigrid::solve_coarsest(const Row* r, Row* z) {
  const std::size_t rows = levels_.back().matrix.rows();
  for (std::size_t i = 0; i < rows; ++i) {
    coarsest_solution_.segment<3>(static_cast<Eigen::Index>(3 * i)) = r[i].head<3>().cast<double>();
  }
  coarsest_factor_.solveInPlace(coarsest_solution_);
  for (std::size_t i = 0; i < rows; ++i) {
    z[i] << coarsest_solution_.segment<3>(static_cast<Eigen::Index>(3 * i)).cast<float>(), 0.0f;
  }
}

// The cycle from level k down, for level k's r into its z (the second visit's r and z when
// `second`). On the fine level, r comes from `fine_r` and z goes to `fine_z` (doubles, three
// a row), converted in the smoothing passes, and the cycle returns r.z (0 below it).
double AggregationMultigrid::cycle(std::size_t k, PassTeam& team, bool second, const double* fine_r, double* fine_z) {
  Level& level = levels_[k];
  Row* r = (second ? level.r_second : level.r).data();
  Row* z = (second ? level.z_second : level.z).data();
  if (k + 1 == levels_.size()) {
    solve_coarsest(r, z);
    return 0.0;
  }
  const FloatBlockMatrix& a = level.matrix;
  Level& next = levels_[k + 1];
  Row* w = level.w.data();
  // Pre-smoothing from zero: w = s D^-1 r.
  team.pass(a.rows(), kCycleRows, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (fine_r) r[i] = FloatBlockMatrix::row_of(fine_r + 3 * i);
      w[i] = kSmoothing * FloatBlockMatrix::times(level.inverse_diagonal[i], r[i]);
    }
  });
  // Restriction of the residual: r_c = P^T (r - A w).
  team.pass(next.matrix.rows(), kCycleAggregates, [&](std::size_t begin, std::size_t end) {
    for (std::size_t g = begin; g < end; ++g) {
      Row sum = Row::Zero();
      for (std::uint32_t m = level.member_start[g]; m < level.member_start[g + 1]; ++m) {
        const std::uint32_t i = level.members[m];
        sum += r[i] - a.row_times(i, w);
      }
      next.r[g] = sum;
    }
  });
  cycle(k + 1, team, false);
  // W-cycle: a second visit of the next level for the first's residual, r_c - A_c z_c, whose
  // solution is added to the first's in the prolongation. The coarse levels are a fifth of
  // the work and less, and their second visit took the W4 cloth from 36 to 25 iterations a
  // step.
  const bool w_cycle = k + 2 < levels_.size();
  if (w_cycle) {
    const FloatBlockMatrix& c = next.matrix;
    team.pass(c.rows(), kCycleRows, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) next.r_second[i] = next.r[i] - c.row_times(i, next.z.data());
    });
    cycle(k + 1, team, true);
  }
  // Prolongation, in place (each row reads only its own aggregate): u = w + s P z_c.
  team.pass(a.rows(), kCycleRows, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t g = level.aggregate_of[i];
      w[i] += kCoarseScale * (w_cycle ? Row(next.z[g] + next.z_second[g]) : next.z[g]);
    }
  });
  // Post-smoothing: z = u + s D^-1 (r - A u), and on the fine level r.z in double.
  const auto post_smooth = [&](std::size_t begin, std::size_t end) {
    double rz = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      const Row zi = w[i] + kSmoothing * FloatBlockMatrix::times(level.inverse_diagonal[i], r[i] - a.row_times(i, w));
      if (fine_z) {
        for (int c = 0; c < 3; ++c) {
          fine_z[3 * i + c] = zi[c];
          rz += fine_r[3 * i + c] * double(zi[c]);
        }
      } else {
        z[i] = zi;
      }
    }
    return rz;
  };
  if (fine_z) return team.sum(a.rows(), kCycleRows, partial_, post_smooth);
  team.pass(a.rows(), kCycleRows, post_smooth);
  return 0.0;
}

}  // namespace plume
