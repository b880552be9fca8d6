#pragma once
// A burst: `count` particles at once, `time` seconds after the emitter starts.
#include <cstdint>
#include <span>

namespace plume {

struct Burst {
  double time = 0.0;
  std::uint32_t count = 0;
};

// Particles of the bursts whose time falls in [from, to): each burst fires in exactly one
// of a run of consecutive steps.
[[nodiscard]] inline std::uint64_t burst_count(std::span<const Burst> bursts, double from, double to) noexcept {
  std::uint64_t n = 0;
  for (const Burst& b : bursts) n += b.time >= from && b.time < to ? b.count : 0;
  return n;
}

}  // namespace plume
