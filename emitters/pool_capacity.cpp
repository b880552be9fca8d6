#include "emitters/pool_capacity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plume {
namespace {

std::uint64_t total_bursts(const Emitter& e) {
  std::uint64_t n = 0;
  for (const Burst& b : e.bursts) n += b.count;
  return n;
}

// ceil(x) as a count, saturating where a double no longer fits.
std::uint64_t whole(double x) {
  constexpr double kLargest = 0x1.0p63;
  return x >= kLargest ? std::numeric_limits<std::uint64_t>::max() / 2 : static_cast<std::uint64_t>(std::ceil(x));
}

}  // namespace

std::uint64_t peak_live(const Emitter& emitter, double dt) {
  const double window = emitter.attributes.lifetime.hi + dt;
  return whole(emitter.rate * window) + 1 + total_bursts(emitter);
}

std::uint64_t peak_children(const Emitter& parent, const DeathBurst& burst, double dt) {
  const FloatRange& lives = parent.attributes.lifetime;
  const double window = burst.attributes.lifetime.hi + dt + (lives.hi - lives.lo);
  const std::uint64_t parents = whole(parent.rate * window) + 1 + total_bursts(parent);
  const std::uint64_t cap = std::numeric_limits<std::uint64_t>::max() / 2;
  return parents > cap / std::max<std::uint64_t>(burst.count, 1) ? cap : parents * burst.count;
}

}  // namespace plume
