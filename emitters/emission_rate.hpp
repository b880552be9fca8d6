#pragma once
// Continuous emission at `rate` particles per second. Each step is due rate * dt particles;
// the whole part is spawned and the fraction carried to the next step, so over any stretch
// of steps the count spawned is within one particle of rate times the time elapsed.
#include <cmath>
#include <cstdint>

namespace plume {

class EmissionRate {
 public:
  explicit EmissionRate(double rate = 0.0) : rate_(rate) {}

  // Particles due over the next dt seconds.
  // The particles per second and the fraction owed: what a checkpoint keeps of the clock.
  [[nodiscard]] double rate() const noexcept { return rate_; }
  [[nodiscard]] double carry() const noexcept { return carry_; }
  void restore(double rate, double carry) noexcept {
    rate_ = rate;
    carry_ = carry;
  }

  std::uint64_t due(double dt) noexcept {
    const double owed = carry_ + rate_ * dt;
    const double whole = std::floor(owed);
    carry_ = owed - whole;
    return static_cast<std::uint64_t>(whole);
  }

 private:
  double rate_;
  double carry_ = 0.0;  // in [0, 1)
};

}  // namespace plume
