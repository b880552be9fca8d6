#pragma once
// FNV-1a, 64 bits (Fowler, Noll, Vo): h = (h xor byte) * 1099511628211 from 14695981039346656037.
// A flipped bit changes the hash, a swapped pair of bytes too; enough to tell a damaged
// checkpoint from a whole one (it is no defence against a forger, and needs none).
#include <cstdint>
#include <span>
#include <string_view>

namespace plume {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;

[[nodiscard]] constexpr std::uint64_t fnv1a(std::span<const std::uint8_t> bytes, std::uint64_t h = kFnvOffset) noexcept {
  for (const std::uint8_t byte : bytes) {
    h ^= byte;
    h *= 1099511628211ull;
  }
  return h;
}

[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view text, std::uint64_t h = kFnvOffset) noexcept {
  for (const char c : text) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace plume
