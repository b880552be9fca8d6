#include "effects/world/step_clock.hpp"

#include <algorithm>
#include <cmath>

namespace plume {
namespace {

// A frame that is a whole number of steps computes as a whisker less (1/60 over 1/240 is
// 3.9999999999999996); owing that whisker would put each frame's last step off a frame.
constexpr double kStepTolerance = 1e-9;

}  // namespace

std::size_t pay_steps(double& pending, double& dropped, double frame_dt, double dt, std::size_t cap) {
  pending += frame_dt;
  const double owed = std::floor(pending / dt + kStepTolerance);
  const auto most = static_cast<double>(cap);
  const std::size_t steps = static_cast<std::size_t>(std::min(owed, most));
  pending = std::max(0.0, pending - static_cast<double>(steps) * dt);
  if (owed > most) {
    // Keep the fraction of a step owed; drop the whole steps beyond the cap.
    const double beyond = (owed - most) * dt;
    dropped += beyond;
    pending = std::max(0.0, pending - beyond);
  }
  return steps;
}

}  // namespace plume
