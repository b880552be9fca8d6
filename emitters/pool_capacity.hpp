#pragma once
// How many particles an emitter can have alive at once, to size its pool before the first
// step so that stepping never allocates.
//
// A particle lives at most L_max, so the live ones at any time were spawned within the last
// L_max: at most rate (L_max + dt) + 1 of them (one step's rounding), plus every burst.
// Children of a death burst live at most L_c; the parents that die within any window of
// L_c + dt were spawned within L_c + dt + (L_max - L_min) of each other (lifetimes spread
// deaths by their range), so at most that many rate-spawned parents plus the bursts' die
// in it, each with `count` children.
#include <cstdint>

#include "emitters/death_burst.hpp"
#include "emitters/emitter.hpp"

namespace plume {

[[nodiscard]] std::uint64_t peak_live(const Emitter& emitter, double dt);
[[nodiscard]] std::uint64_t peak_children(const Emitter& parent, const DeathBurst& burst, double dt);

}  // namespace plume
