#pragma once
// A 64-bit FNV-1a hash over the exact bits of floats: two states hash equal only if they
// are bit-identical (up to hash collisions), which is what the determinism tests compare.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

namespace plume {

class StateHash {
 public:
  void add(float value) noexcept { add_bits(std::bit_cast<std::uint32_t>(value), 4); }
  void add(std::uint64_t value) noexcept { add_bits(value, 8); }
  [[nodiscard]] std::uint64_t value() const noexcept { return h_; }
  // Sixteen lower-case hex digits.
  [[nodiscard]] std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h_));
    return text;
  }

 private:
  void add_bits(std::uint64_t bits, int bytes) noexcept {
    for (int i = 0; i < bytes; ++i) {
      h_ ^= (bits >> (8 * i)) & 0xffu;
      h_ *= 0x100000001b3ull;
    }
  }
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace plume
