#pragma once
// The attribute half of every random key an emitter draws: a particle's n-th random number
// is random_unit(seed, serial, draw), so each attribute of each particle has its own number,
// the same whatever order or thread spawns it.
#include <cstdint>

namespace plume {

enum class SpawnDraw : std::uint64_t {
  shape_a, shape_b, shape_c,     // where in the spawn shape
  direction_a, direction_b,      // which way within the direction cone
  speed,
  lifetime,
  colour,
  size,
  shell_turn,                    // a burst's rotation of its shell of directions
  shell_colour,                  // a burst's colour, drawn once per burst
};

constexpr std::uint64_t key(SpawnDraw d) noexcept { return static_cast<std::uint64_t>(d); }

}  // namespace plume
