#pragma once
// The largest step an integrator takes stably on a spring-mass system, found by bisection.
//
// A run at step h is stable when, over `horizon` seconds (and at least min_steps steps),
// after every step: every position and velocity is finite, no spring is stretched beyond
// max_stretch times its rest length, and the mechanical energy never exceeds its initial
// value by more than energy_slack joules (with gravity the only field doing work, which
// its potential accounts for, a stable run can only lose energy, up to the method's error).
// An unstable explicit step fails all three within a few dozen steps: its fastest spring
// mode grows by a fixed factor every step.
//
// The search assumes stability is monotone in h (true of each method's linear stability
// region on a damped spring). From a first guess it halves the step until a run is stable
// (or doubles it until one is not) to bracket the limit, then halves the bracket in log h
// until high / low <= 1 + tolerance, and returns low. Unstable runs stop at their first
// bad step, so the cost is mostly the stable runs': horizon / h steps each.
#include <functional>
#include <optional>

#include "core/integrator.hpp"
#include "systems/particle_system.hpp"

namespace plume {

struct StabilityCriterion {
  double horizon = 1.0;      // seconds simulated
  int min_steps = 100;       // at least this many steps, whatever h
  double max_stretch = 1.5;  // length / rest length
  double energy_slack = 0.0;  // joules above the initial energy
};

// Whether a fresh system from make() stays stable under `method` at step h.
bool stays_stable(const std::function<ParticleSystem()>& make, Integrator method, double h,
                  const StabilityCriterion& criterion);

struct StableStep {
  double h = 0.0;             // the largest stable step found
  bool capped = false;        // stable even at the top of the range: h is a lower bound
  int runs = 0;               // trial runs taken
};

// The largest stable step in [lowest, highest], searched from `guess`, to a relative
// `tolerance`. nullopt when even `lowest` is unstable.
std::optional<StableStep> largest_stable_step(const std::function<ParticleSystem()>& make, Integrator method,
                                              double guess, double lowest, double highest, double tolerance,
                                              const StabilityCriterion& criterion);

}  // namespace plume
