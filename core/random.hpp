#pragma once
// Counter-based random numbers: a value is a pure function of (seed, particle serial,
// attribute), never the next draw of a shared stream. Any thread may draw any particle's
// numbers in any order and get the same results, which is what keeps spawning
// deterministic at every thread count.
//
// The mixer is SplitMix64's finaliser (Steele, Lea & Flood 2014), applied per key word so
// that neighbouring serials and attributes give unrelated outputs.
#include <cstdint>

namespace plume {

constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

constexpr std::uint64_t random_bits(std::uint64_t seed, std::uint64_t serial, std::uint64_t attribute) noexcept {
  return mix64(mix64(mix64(seed) ^ serial) ^ attribute);
}

// Uniform in [0, 1), from the top 24 bits: every value is exactly representable in float.
constexpr float random_unit(std::uint64_t seed, std::uint64_t serial, std::uint64_t attribute) noexcept {
  return static_cast<float>(random_bits(seed, serial, attribute) >> 40) * 0x1.0p-24f;
}

// Uniform in [lo, hi).
constexpr float random_range(std::uint64_t seed, std::uint64_t serial, std::uint64_t attribute, float lo,
                             float hi) noexcept {
  return lo + (hi - lo) * random_unit(seed, serial, attribute);
}

}  // namespace plume
