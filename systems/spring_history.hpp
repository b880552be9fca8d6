#pragma once
// What BDF2 on a spring mesh carries from one step to the next: every particle's position
// and velocity one step back, and the size of the step taken since. It is part of the
// mesh's state, as its positions and velocities are (ParticleSystem::spring_history()): a
// checkpoint that saves the pool and this, and restores both, resumes bit-identically.
// A history that does not hold (none yet, another step size, another particle count) makes
// the next BDF2 step an implicit Euler one, which starts a history again.
#include <cstddef>
#include <vector>

namespace plume {

struct SpringHistory {
  // By particle index, the state before the last step.
  std::vector<float> x, y, z, vx, vy, vz;
  double step = 0.0;  // the h of the last step; 0: no history

  [[nodiscard]] bool holds(std::size_t particles, double h) const noexcept { return step == h && x.size() == particles; }
  // Forgets the history (the state was set from outside): the next step bootstraps.
  void clear() noexcept { step = 0.0; }
  // Sizes the columns for `particles` (allocates only when they grow).
  void resize(std::size_t particles) {
    for (std::vector<float>* c : {&x, &y, &z, &vx, &vy, &vz}) c->resize(particles);
  }
};

}  // namespace plume
