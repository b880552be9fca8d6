#pragma once
// A handle to an effect in a World: the effect's slot index and the slot's generation, packed
// in 64 bits. Generations start at 1, so the all-zero handle is null. A slot's generation
// moves on each time the slot is reused, so a handle to an effect that has finished (or was
// stopped and has died out) no longer matches and the World rejects it.
#include <cstdint>

namespace plume {

class EffectHandle {
 public:
  constexpr EffectHandle() = default;  // null
  constexpr EffectHandle(std::uint32_t index, std::uint32_t generation)
      : bits_(static_cast<std::uint64_t>(generation) << 32 | index) {}

  [[nodiscard]] constexpr std::uint32_t index() const noexcept { return static_cast<std::uint32_t>(bits_); }
  [[nodiscard]] constexpr std::uint32_t generation() const noexcept { return static_cast<std::uint32_t>(bits_ >> 32); }
  [[nodiscard]] constexpr std::uint64_t bits() const noexcept { return bits_; }
  constexpr explicit operator bool() const noexcept { return bits_ != 0; }
  friend constexpr bool operator==(EffectHandle, EffectHandle) = default;

 private:
  std::uint64_t bits_ = 0;
};

}  // namespace plume
