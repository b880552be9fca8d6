#include "systems/stability_search.hpp"

#include <algorithm>
#include <cmath>

#include "systems/mechanical_energy.hpp"

namespace plume {

bool stays_stable(const std::function<ParticleSystem()>& make, Integrator method, double h,
                  const StabilityCriterion& c) {
  ParticleSystem system = make();
  const double bound = mechanical_energy(system).total() + c.energy_slack;
  const auto steps = static_cast<long long>(std::max(std::ceil(c.horizon / h), static_cast<double>(c.min_steps)));
  for (long long i = 0; i < steps; ++i) {
    system.step(method, h);
    if (!state_is_finite(system.pool())) return false;
    if (!(max_spring_stretch(system) <= c.max_stretch)) return false;
    if (!(mechanical_energy(system).total() <= bound)) return false;
  }
  return true;
}

std::optional<StableStep> largest_stable_step(const std::function<ParticleSystem()>& make, Integrator method,
                                              double guess, double lowest, double highest, double tolerance,
                                              const StabilityCriterion& criterion) {
  StableStep found;
  const auto stable = [&](double h) {
    ++found.runs;
    return stays_stable(make, method, h, criterion);
  };
  double low = 0.0, high = 0.0;  // stable and unstable ends of the bracket
  double h = std::clamp(guess, lowest, highest);
  if (stable(h)) {
    low = h;
    while (high == 0.0) {
      if (low >= highest) {
        found.h = low;
        found.capped = true;
        return found;
      }
      h = std::min(2.0 * low, highest);
      (stable(h) ? low : high) = h;
    }
  } else {
    high = h;
    while (low == 0.0) {
      if (high <= lowest) return std::nullopt;
      h = std::max(0.5 * high, lowest);
      (stable(h) ? low : high) = h;
    }
  }
  while (high / low > 1.0 + tolerance) {
    const double mid = std::sqrt(low * high);  // the midpoint in log h
    (stable(mid) ? low : high) = mid;
  }
  found.h = low;
  return found;
}

}  // namespace plume
