#pragma once
// Springs coupling particles of one pool, accumulated without races or atomics: each
// particle gathers the forces of the springs that touch it (a CSR incidence list), so
// every thread writes only its own particles' accumulators and the sum runs in a fixed
// order. Each spring is evaluated from both ends, twice the arithmetic of a scatter, and
// the price of bit-identical results at any thread count.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/forces/damped_spring.hpp"

namespace plume {

class SpringSet {
 public:
  SpringSet() = default;
  // Springs must name particles below `particles`; throws std::invalid_argument otherwise.
  SpringSet(std::vector<DampedSpring> springs, std::size_t particles);

  [[nodiscard]] bool empty() const noexcept { return springs_.empty(); }
  [[nodiscard]] std::span<const DampedSpring> springs() const noexcept { return springs_; }

  // The springs touching particle i, each as spring index * 2 + (1 if i is its end b).
  [[nodiscard]] std::span<const std::uint32_t> incidences(std::size_t i) const noexcept {
    return {incident_.data() + first_[i], incident_.data() + first_[i + 1]};
  }

  // Adds the spring forces on particles [begin, end). Positions and velocities are indexed
  // by particle; the accumulators too.
  void accumulate(std::size_t begin, std::size_t end, const float* const x[3],
                  const float* const v[3], float* const f[3]) const;

 private:
  std::vector<DampedSpring> springs_;
  std::vector<std::uint32_t> first_;     // particle i's incidences: [first_[i], first_[i+1])
  std::vector<std::uint32_t> incident_;  // spring index * 2 + (1 if the particle is end b)
};

}  // namespace plume
