#pragma once
// Smooth procedural value noise on the integer lattice, with its exact gradient: the
// building block of curl-noise turbulence (forces/curl_noise.hpp) and flicker.
//
// Each lattice point gets a pseudo-random value in [-1, 1) from a 32-bit integer hash of its
// coordinates; between points the values are blended with the quintic fade
//   s(f) = 6 f^5 - 15 f^4 + 10 f^3,   s'(f) = 30 f^2 (f - 1)^2,
// whose first and second derivatives vanish at the cell faces, so the noise is C2 across
// cells and its analytic gradient is continuous. Everything is integer and float arithmetic
// without branches or tables, so loops over particles vectorise.
#include <cstdint>

namespace plume {

// lowbias32 (Chris Wellons' hash prospector): a full-avalanche 32-bit finaliser.
constexpr std::uint32_t hash32(std::uint32_t h) noexcept {
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

// Hash bits to [-1, 1): the top 24 bits are exact in float.
constexpr float hash_to_signed_unit(std::uint32_t h) noexcept {
  return static_cast<float>(static_cast<std::int32_t>(h >> 8)) * 0x1.0p-23f - 1.0f;
}

constexpr float quintic_fade(float f) noexcept { return f * f * f * (f * (f * 6.0f - 15.0f) + 10.0f); }
constexpr float quintic_fade_slope(float f) noexcept {
  const float g = f * (f - 1.0f);
  return 30.0f * g * g;
}

// Lattice coordinate of p and p's offset in its cell, without floorf (which needs SSE4.1 to
// vectorise): truncate, then step down for negative non-integers. |p| must stay below 2^31.
struct LatticeCell {
  std::int32_t index;
  float offset;  // in [0, 1)
};
constexpr LatticeCell lattice_cell(float p) noexcept {
  std::int32_t i = static_cast<std::int32_t>(p);
  i -= p < static_cast<float>(i) ? 1 : 0;
  return {i, p - static_cast<float>(i)};
}

// Multipliers that spread lattice coordinates over the hash's input (large odd constants).
inline constexpr std::uint32_t kLatticeX = 0x8da6b343u;
inline constexpr std::uint32_t kLatticeY = 0xd8163841u;
inline constexpr std::uint32_t kLatticeZ = 0xcb1ab31fu;

// One-dimensional value noise in [-1, 1), smooth in s: for flicker over time.
constexpr float value_noise_1d(float s, std::uint32_t seed) noexcept {
  const LatticeCell c = lattice_cell(s);
  const std::uint32_t h = static_cast<std::uint32_t>(c.index) * kLatticeX + seed;
  const float a = hash_to_signed_unit(hash32(h)), b = hash_to_signed_unit(hash32(h + kLatticeX));
  return a + quintic_fade(c.offset) * (b - a);
}

}  // namespace plume
