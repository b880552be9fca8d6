#include "systems/spring_implicit_euler.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/parallel.hpp"
#include "core/particle_block.hpp"
#include "systems/phase_timer.hpp"
#include "systems/velocity_damping.hpp"

namespace plume {
namespace {

// A free particle's rows gather a dozen or so springs each: 64 particles a task.
constexpr std::size_t kAssemblyGrain = 64;
// Springs of a row linearised ahead of their sums (a cloth's row has a dozen).
constexpr std::size_t kLinearisedChunk = 16;
// A cap on conjugate-gradient iterations: the stiff cloths of the tests converge in a few
// hundred; a solve that reaches the cap keeps its best iterate.
constexpr int kMaxIterations = 1000;
// A coupling is strong for the multigrid's aggregates when its spring is at least half as
// stiff as the particle's stiffest.
constexpr float kStrongCoupling = 0.5f;

// One spring seen from its end a, linearised: with u the unit vector from b to a, l its
// length and t = max(0, 1 - rest / l) (no transverse stiffness while slack),
//   df_a/dx_a = -(across I + along u u^T),  across = k_s t,  along = k_s (1 - t),
//   df_a/dv_a = -k_d u u^T,
// both symmetric and the same seen from b. Each is a multiple of I plus one of u u^T, so
// the coupling and its product with a vector take a few scalars instead of 3x3 products.
struct SpringLinearisation {
  Vec3 u = Vec3::Zero();
  double length = 0.0;
  double across = 0.0, along = 0.0;
};

SpringLinearisation linearise(const DampedSpring& s, const Vec3& l) {
  const double length_squared = l.squaredNorm();
  if (!(length_squared > 0.0)) return {};  // coincident ends: no direction, no stiffness
  const double inverse_length = 1.0 / std::sqrt(length_squared);
  const double t = std::max(0.0, 1.0 - s.rest_length * inverse_length);
  const double across = s.stiffness * t;
  return {l * inverse_length, length_squared * inverse_length, across, s.stiffness - across};
}

Vec3 at(const ParticleSpan& s, std::size_t i) { return {s.x[i], s.y[i], s.z[i]}; }
Vec3 velocity_at(const ParticleSpan& s, std::size_t i) { return {s.vx[i], s.vy[i], s.vz[i]}; }

}  // namespace

void SpringImplicitEuler::build_pattern(const SpringSet& springs, const float* inverse_mass, std::size_t n) {
  pinned_.resize(n);
  unknown_of_.assign(n, -1);
  particle_of_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    pinned_[i] = inverse_mass[i] > 0.0f ? 0 : 1;
    if (!pinned_[i]) {
      unknown_of_[i] = static_cast<std::int32_t>(particle_of_.size());
      particle_of_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  const auto other_end = [&](std::uint32_t code) {
    const DampedSpring& s = springs.springs()[code / 2];
    return (code & 1u) ? s.a : s.b;
  };

  incidence_start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) incidence_start_[i + 1] = incidence_start_[i] + static_cast<std::uint32_t>(springs.incidences(i).size());
  block_of_incidence_.assign(incidence_start_[n], -1);

  std::vector<std::vector<std::uint32_t>> neighbours(particle_of_.size());
  for (std::size_t f = 0; f < particle_of_.size(); ++f) {
    std::vector<std::uint32_t>& row = neighbours[f];
    row.assign(1, static_cast<std::uint32_t>(f));
    for (std::uint32_t code : springs.incidences(particle_of_[f])) {
      if (const std::int32_t j = unknown_of_[other_end(code)]; j >= 0) row.push_back(static_cast<std::uint32_t>(j));
    }
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
  }
  system_.set_pattern(particle_of_.size(), [&](std::size_t f) { return std::span<const std::uint32_t>(neighbours[f]); });
  for (std::size_t f = 0; f < particle_of_.size(); ++f) {
    const std::uint32_t i = particle_of_[f];
    const auto* first = system_.column.data() + system_.row_start[f];
    const auto* last = system_.column.data() + system_.row_start[f + 1];
    const auto codes = springs.incidences(i);
    for (std::size_t k = 0; k < codes.size(); ++k) {
      const std::int32_t j = unknown_of_[other_end(codes[k])];
      block_of_incidence_[incidence_start_[i] + k] =
          j >= 0 ? static_cast<std::int32_t>(std::lower_bound(first, last, static_cast<std::uint32_t>(j)) - system_.column.data())
                 : -1;
    }
  }
  // Multigrid aggregates follow each particle's stiffest springs (a cloth's stretch springs,
  // not its shear and bend ones): error smooth along them is what block Jacobi leaves.
  std::vector<float> stiffness(system_.column.size(), 0.0f);
  std::vector<std::uint8_t> strong(system_.column.size(), 0);
  for (std::size_t f = 0; f < particle_of_.size(); ++f) {
    const std::uint32_t i = particle_of_[f];
    const auto codes = springs.incidences(i);
    float stiffest = 0.0f;
    for (std::size_t k = 0; k < codes.size(); ++k) {
      const float k_s = springs.springs()[codes[k] / 2].stiffness;
      stiffest = std::max(stiffest, k_s);
      if (const std::int32_t b = block_of_incidence_[incidence_start_[i] + k]; b >= 0) {
        stiffness[static_cast<std::size_t>(b)] = std::max(stiffness[static_cast<std::size_t>(b)], k_s);
      }
    }
    for (std::uint32_t b = system_.row_start[f]; b < system_.row_start[f + 1]; ++b) {
      strong[b] = stiffness[b] >= kStrongCoupling * stiffest ? 1 : 0;
    }
  }
  const auto unknowns = static_cast<Eigen::Index>(3 * particle_of_.size());
  rhs_.setZero(unknowns);
  dv_.setZero(unknowns);
  solver_.reserve(unknowns);
  preconditioner_.build(system_, std::move(strong));
  mass_norm_ = 0.0;
  for (std::uint32_t i : particle_of_) mass_norm_ += 3.0 / (double(inverse_mass[i]) * inverse_mass[i]);
  mass_norm_ = std::sqrt(mass_norm_);
}

bool SpringImplicitEuler::restore_warm_start(const SpringSet& springs, const float* inverse_mass, std::size_t n,
                                             std::span<const double> dv) {
  build_pattern(springs, inverse_mass, n);
  if (static_cast<Eigen::Index>(dv.size()) != dv_.size()) return false;
  std::copy(dv.begin(), dv.end(), dv_.data());
  return true;
}

void SpringImplicitEuler::accumulate_fields(const ParticleModel& model, const ParticleSpan& state, const float* mass,
                                            double t, std::uint64_t step) {
  const std::size_t n = state.n;
  if (f_[0].capacity() < n) {
    for (auto& c : f_) c.reset(n);
  }
  float* f[3] = {f_[0].data(), f_[1].data(), f_[2].data()};
  parallel_blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (float* c : f) std::fill(c + b, c + e, 0.0f);
    const ParticleBlock block{e - b, state.x + b, state.y + b, state.z + b, state.vx + b, state.vy + b,
                              state.vz + b, mass + b, f[0] + b, f[1] + b, f[2] + b};
    for (const ForceField& force : model.forces) accumulate(force, block, t, step);
  });
}

void SpringImplicitEuler::step(const ParticleModel& model, const ParticleSpan& state, const float* inverse_mass,
                               const float* mass, double t, std::uint64_t step, double h, double* seconds) {
  timed(seconds, [&] { assemble(model, state, inverse_mass, mass, t, step, h, nullptr); });
  timed(seconds, [&] { solve(); });
  timed(seconds, [&] { apply(state, h, false, nullptr); });
}

void SpringImplicitEuler::step_bdf2(const ParticleModel& model, const ParticleSpan& state, const float* inverse_mass,
                                    const float* mass, double t, std::uint64_t step, double h, SpringHistory& history,
                                    double* seconds) {
  const bool bdf2 = history.holds(state.n, h);
  timed(seconds, [&] { assemble(model, state, inverse_mass, mass, t, step, h, bdf2 ? &history : nullptr); });
  timed(seconds, [&] { solve(); });
  timed(seconds, [&] {
    history.resize(state.n);
    apply(state, h, bdf2, &history);
    history.step = h;
  });
}

// The system (M - h df/dv - h^2 df/dx) dv = h (f0 + h df/dx v0) over the free particles
// (BDF2's, with b = 2h/3 for h and its history terms, when `bdf2` is given),
// one particle's three rows per task: each row gathers its own springs, so no two tasks
// write the same value. As df_a/dx_b = -df_a/dx_a, each spring adds its coupling
// C = h df_a/dv_a + h^2 df_a/dx_a to the block of a free neighbour b and takes it off the
// diagonal block (a pinned neighbour's column has left the system), and adds
// h^2 df_a/dx_a (v_a - v_b) to the right-hand side. Each task refreshes the multigrid's
// finest level from the rows it has just written, while they are in its cache.
void SpringImplicitEuler::assemble(const ParticleModel& model, const ParticleSpan& state, const float* inverse_mass,
                                   const float* mass, double t, std::uint64_t step, double h,
                                   const SpringHistory* bdf2) {
  const std::size_t n = state.n;
  const SpringSet& springs = model.springs;
  bool repin = pinned_.size() != n;
  for (std::size_t i = 0; i < n && !repin; ++i) repin = (pinned_[i] != 0) != !(inverse_mass[i] > 0.0f);
  if (repin) build_pattern(springs, inverse_mass, n);

  accumulate_fields(model, state, mass, t, step);
  const double drag = velocity_damping(model.forces);  // df/dv = -drag I from the fields
  // BDF2's (x_n - x_{n-1})/3 and (v_n - v_{n-1})/3 of particle i.
  const auto moved = [&](std::size_t i) -> Vec3 {
    return Vec3(double(state.x[i]) - bdf2->x[i], double(state.y[i]) - bdf2->y[i], double(state.z[i]) - bdf2->z[i]) /
           3.0;
  };
  const auto sped = [&](std::size_t i) -> Vec3 {
    return Vec3(double(state.vx[i]) - bdf2->vx[i], double(state.vy[i]) - bdf2->vy[i],
                double(state.vz[i]) - bdf2->vz[i]) /
           3.0;
  };
  const double b = bdf2 ? 2.0 * h / 3.0 : h;

  parallel_blocks(particle_of_.size(), kAssemblyGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const std::uint32_t i = particle_of_[f];
      for (std::uint32_t k = system_.row_start[f]; k < system_.row_start[f + 1]; ++k) system_.blocks[k] = {};
      BlockSparseMatrix::Block diagonal = BlockSparseMatrix::Block::scaled_outer(mass[i] + b * drag, 0.0, Vec3::Zero());
      Vec3 rhs = b * Vec3(f_[0][i], f_[1][i], f_[2][i]);
      const Vec3 xi = at(state, i), vi = velocity_at(state, i);
      Vec3 moved_i = Vec3::Zero();
      if (bdf2) {
        const Vec3 sped_i = sped(i);
        rhs += mass[i] * sped_i;
        dv_.segment<3>(static_cast<Eigen::Index>(3 * f)) = 3.0 * sped_i;  // the warm start v_n - v_{n-1}
        moved_i = moved(i);
      }
      const auto codes = springs.incidences(i);
      // The row's springs in chunks: first each one's direction and length (a square root and
      // a division, independent from spring to spring, so their latencies overlap), then
      // their sums into the row.
      SpringLinearisation chunk[kLinearisedChunk];
      for (std::size_t first = 0; first < codes.size(); first += kLinearisedChunk) {
        const std::size_t count = std::min(kLinearisedChunk, codes.size() - first);
        for (std::size_t c = 0; c < count; ++c) {
          const DampedSpring& s = springs.springs()[codes[first + c] / 2];
          chunk[c] = linearise(s, xi - at(state, (codes[first + c] & 1u) ? s.a : s.b));
        }
        for (std::size_t c = 0; c < count; ++c) {
          const std::size_t k = first + c;
          const DampedSpring& s = springs.springs()[codes[k] / 2];
          const std::uint32_t j = (codes[k] & 1u) ? s.a : s.b;
          const SpringLinearisation& spring = chunk[c];
          // C = b df/dv + b^2 df/dx = -(b^2 across) I - (b k_d + b^2 along) u u^T.
          const BlockSparseMatrix::Block coupling = BlockSparseMatrix::Block::scaled_outer(
              -b * b * spring.across, -(b * s.damping + b * b * spring.along), spring.u);
          diagonal -= coupling;
          if (const std::int32_t block = block_of_incidence_[incidence_start_[i] + k]; block >= 0) {
            system_.blocks[static_cast<std::size_t>(block)] += coupling;
          }
          // The spring's force on a, f = -(k_s (l - rest) + k_d (v_a - v_b).u) u (as
          // spring_force, in double), and b df/dx w, for w = b (v_a - v_b) plus BDF2's
          // (x_a - x_b) history terms.
          const Vec3 relative = vi - velocity_at(state, j);
          rhs -= (b * (s.stiffness * (spring.length - s.rest_length) + s.damping * spring.u.dot(relative))) * spring.u;
          Vec3 w = b * relative;
          if (bdf2) w += moved_i - moved(j);
          rhs -= b * (spring.across * w + (spring.along * spring.u.dot(w)) * spring.u);
        }
      }
      system_.blocks[system_.diagonal[f]] += diagonal;
      rhs_.segment<3>(static_cast<Eigen::Index>(3 * f)) = rhs;
    }
    preconditioner_.update_fine_rows(begin, end);
  });
  preconditioner_.update_coarse_levels();
}

// Multigrid-preconditioned conjugate gradient for dv, warm-started from the last step's.
void SpringImplicitEuler::solve() {
  // The residual is a momentum, about M times the velocity error. Solve to a velocity error
  // of ~10 um/s (at 60 Hz 0.17 um a step, below what float positions near 2 m resolve), or
  // to a relative 1e-6 when the right-hand side is large; a near-zero right-hand side (a cloth
  // at rest) then costs a handful of iterations instead of chasing a relative tolerance.
  const double rhs_norm = rhs_.norm();
  const double tolerance = std::clamp(rhs_norm > 0.0 ? 1e-5 * mass_norm_ / rhs_norm : 1.0, 1e-6, 0.5);
  const BlockConjugateGradient::Result solved =
      solver_.solve(system_, preconditioner_, rhs_, dv_, tolerance, kMaxIterations);
  iterations_ = solved.iterations;
  residual_ = solved.relative_residual;
}

// v1 = v0 + dv (pinned particles keep theirs), then x1 = x0 + h v1, or BDF2's
// x1 = x0 + (x0 - x_{-1})/3 + (2h/3) v1 for free particles. `record` takes (x0, v0).
void SpringImplicitEuler::apply(const ParticleSpan& state, double h, bool bdf2, SpringHistory* record) const {
  const float hf = static_cast<float>(h);
  const float bf = static_cast<float>(2.0 * h / 3.0);
  float* const x[3] = {state.x, state.y, state.z};
  float* const v[3] = {state.vx, state.vy, state.vz};
  float* const past_x[3] = {record ? record->x.data() : nullptr, record ? record->y.data() : nullptr,
                            record ? record->z.data() : nullptr};
  float* const past_v[3] = {record ? record->vx.data() : nullptr, record ? record->vy.data() : nullptr,
                            record ? record->vz.data() : nullptr};
  parallel_blocks(state.n, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const std::int32_t f = unknown_of_[i];
      for (int c = 0; c < 3; ++c) {
        const float x0 = x[c][i], v0 = v[c][i];
        const float v1 = f >= 0 ? v0 + static_cast<float>(dv_[3 * f + c]) : v0;
        v[c][i] = v1;
        x[c][i] = bdf2 && f >= 0 ? x0 + (x0 - past_x[c][i]) / 3.0f + bf * v1 : x0 + hf * v1;
        if (record) {
          past_x[c][i] = x0;
          past_v[c][i] = v0;
        }
      }
    }
  });
}

}  // namespace plume
