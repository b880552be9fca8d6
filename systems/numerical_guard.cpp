#include "systems/numerical_guard.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <variant>

#include "core/parallel.hpp"

namespace plume {
namespace {

// 1 where a particle's position and velocity are within the limits, 0 where not; NaN fails
// the comparisons, !(|a| <= limit). The six tests are 0/1 integers combined with &, not &&
// on bools: all six every time, so a loop over particles has no branch to stop it
// vectorising.
unsigned within_limits(float x, float y, float z, float vx, float vy, float vz, const GuardLimits& limits) noexcept {
  const auto within = [](float a, float limit) { return static_cast<unsigned>(std::fabs(a) <= limit); };
  return within(x, limits.max_position) & within(y, limits.max_position) & within(z, limits.max_position) &
         within(vx, limits.max_speed) & within(vy, limits.max_speed) & within(vz, limits.max_speed);
}

bool bad(const ParticlePool& pool, const GuardLimits& limits, std::size_t i) {
  const auto at = [&](Attribute a) { return pool.column(a)[i]; };
  return within_limits(at(Attribute::px), at(Attribute::py), at(Attribute::pz), at(Attribute::vx), at(Attribute::vy),
                       at(Attribute::vz), limits) == 0;
}

// Any bad particle of n in the state columns x, y, z, vx, vy, vz.
bool any_beyond(const float* const (&state)[6], std::size_t n, const GuardLimits& limits) noexcept {
  const float* __restrict x = state[0];
  const float* __restrict y = state[1];
  const float* __restrict z = state[2];
  const float* __restrict vx = state[3];
  const float* __restrict vy = state[4];
  const float* __restrict vz = state[5];
  unsigned bad = 0;
  for (std::size_t i = 0; i < n; ++i) bad |= within_limits(x[i], y[i], z[i], vx[i], vy[i], vz[i], limits) ^ 1u;
  return bad != 0;
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

struct Rate {
  double lambda = 0.0;  // 1/s
  std::string what;
};

}  // namespace

bool any_beyond(const ParticleSpan& particles, const GuardLimits& limits) noexcept {
  const float* const state[6] = {particles.x, particles.y, particles.z, particles.vx, particles.vy, particles.vz};
  return any_beyond(state, particles.n, limits);
}

std::optional<FaultyParticle> first_fault(const ParticlePool& pool, const GuardLimits& limits, std::size_t from) {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  const std::size_t alive = pool.alive();
  if (from >= alive) return std::nullopt;
  std::atomic<std::size_t> first{kNone};
  parallel_blocks(alive - from, kStreamGrain, [&](std::size_t b, std::size_t e) {
    const std::size_t begin = from + b;
    const float* const state[6] = {pool.column(Attribute::px) + begin, pool.column(Attribute::py) + begin,
                                   pool.column(Attribute::pz) + begin, pool.column(Attribute::vx) + begin,
                                   pool.column(Attribute::vy) + begin, pool.column(Attribute::vz) + begin};
    if (!any_beyond(state, e - b, limits)) return;
    std::size_t i = begin;
    while (!bad(pool, limits, i)) ++i;
    // The minimum over blocks, whatever order they finish in.
    std::size_t seen = first.load(std::memory_order_relaxed);
    while (i < seen && !first.compare_exchange_weak(seen, i, std::memory_order_relaxed)) {
    }
  });
  const std::size_t i = first.load();
  if (i == kNone) return std::nullopt;
  const auto at = [&](Attribute a) { return pool.column(a)[i]; };
  return FaultyParticle{i, pool.serial()[i], Vec3f(at(Attribute::px), at(Attribute::py), at(Attribute::pz)),
                       Vec3f(at(Attribute::vx), at(Attribute::vy), at(Attribute::vz))};
}

std::size_t remove_faults(ParticlePool& pool, const GuardLimits& limits) {
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    if (bad(pool, limits, i)) pool.kill(i);
  }
  return pool.compact();
}

std::string fault_cause(const ParticleModel& model, const ParticlePool& pool, Integrator method, double h) {
  const float* inverse_mass = pool.column(Attribute::inverse_mass);
  float most_inverse_mass = 0.0f;
  for (std::size_t i = 0; i < pool.alive(); ++i) most_inverse_mass = std::max(most_inverse_mass, inverse_mass[i]);
  Rate fastest;
  for (const ForceField& field : model.forces) {
    if (const auto* drag = std::get_if<Drag>(&field)) {
      const double lambda = static_cast<double>(drag->k) * most_inverse_mass;
      if (lambda > fastest.lambda) fastest = {lambda, format("drag (k = %g N s/m, k/m = %g 1/s)", drag->k, lambda)};
    }
  }
  const auto springs = model.springs.springs();
  const std::size_t live = pool.alive();
  for (std::size_t s = 0; s < springs.size(); ++s) {
    const DampedSpring& spring = springs[s];
    if (spring.a >= live || spring.b >= live) continue;
    const double inverse_sum = static_cast<double>(inverse_mass[spring.a]) + inverse_mass[spring.b];
    const double omega = std::sqrt(static_cast<double>(spring.stiffness) * inverse_sum);
    const double damping = static_cast<double>(spring.damping) * inverse_sum;
    if (omega > fastest.lambda) {
      fastest = {omega, "spring " + std::to_string(s) + format(" (k = %g N/m, w = sqrt(k (1/m_a + 1/m_b)) = %g 1/s)", spring.stiffness, omega)};
    }
    if (damping > fastest.lambda) {
      fastest = {damping, "spring " + std::to_string(s) + format(" (damping c = %g N s/m, c (1/m_a + 1/m_b) = %g 1/s)", spring.damping, damping)};
    }
  }
  if (fastest.lambda == 0.0) {
    return "no spring or drag limits the step: look for a force field without bound, or a start out of range";
  }
  const double limit = 2.0 / fastest.lambda;
  const bool oscillating = fastest.what.find("w = sqrt") != std::string::npos;
  if (method == Integrator::euler && oscillating) {
    // Explicit Euler on x'' = -w^2 x multiplies the amplitude by sqrt(1 + h^2 w^2) each step.
    return "explicit Euler adds energy to an oscillation at every step, by sqrt(1 + h^2 w^2) = " +
           format("%.6g", std::sqrt(1.0 + h * h * fastest.lambda * fastest.lambda)) + " for " + fastest.what +
           ": use \"integrator\": \"implicit_euler\" or \"symplectic_euler\"";
  }
  if (h < limit) {
    return format("the step %g s is within the explicit limit h < 2/lambda = %.3g s", h, limit) + " of the stiffest term, " +
           fastest.what + ": look for a force field without bound, or a start out of range";
  }
  const std::string advice = method == Integrator::implicit_euler || method == Integrator::bdf2
                                 ? "a smaller step"
                                 : "\"integrator\": \"implicit_euler\", or a step below " + format("%.3g s (more substeps)", limit);
  return format("the step %g s is beyond the explicit limit h < 2/lambda = %.3g s", h, limit) + " of " + fastest.what +
         ": use " + advice;
}

}  // namespace plume
