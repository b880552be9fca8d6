#pragma once
// The reference problems by name, each with a runner that integrates a fresh copy with any
// AccuracyMethod and measures the max-norm error at the end against its exact solution:
// what `plume accuracy` iterates over.
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "systems/reference/accuracy_method.hpp"

namespace plume {

struct RunSettings {
  double t_end = 1.0;
  std::size_t steps = 1;   // fixed-step methods: this many steps of t_end / steps
  double tolerance = 0.0;  // adaptive methods: the absolute and the relative tolerance
};

struct RunOutcome {
  std::size_t steps = 0;  // accepted steps
  std::size_t rejected = 0;
  std::size_t derivative_evaluations = 0;
  // max_i |x_i - exact_i| at the end; +inf when the state is not finite or the method gave
  // up (implicit Euler's Newton iteration diverged, an adaptive step underflowed).
  double error = std::numeric_limits<double>::infinity();
  double solution_size = 0.0;  // max_i |exact_i|: the scale of the error's round-off floor
  // On a problem with a positive energy (circle, damped_spring): the energy at the end over
  // the exact solution's, the share a method's numerical damping leaves; else empty.
  std::optional<double> energy_kept;
};

struct ReferenceProblem {
  std::string_view name;
  std::string_view summary;
  double t_end;  // where its study ends unless told otherwise
  bool second_order;
  RunOutcome (*run)(const AccuracyMethod& method, const RunSettings& settings);
};

// circle, decay, damped_spring, projectile, kepler, stiff_pair.
std::span<const ReferenceProblem> reference_problems();
const ReferenceProblem* find_reference_problem(std::string_view name);

}  // namespace plume
