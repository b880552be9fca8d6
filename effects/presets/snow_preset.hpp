#pragma once
// The "snow" preset: flakes drifting down at about a metre a second from a wide box
// overhead, pushed by gusty wind and swirled by turbulence, settling on the ground and
// staying there (restitution 0, friction 4: the wind and eddies are too weak to slide a
// flake against it) until they melt away at the end of their lives. Parameters
// (emitter_effect.hpp) and their defaults:
//   rate 300 /s, lifetime [14, 16] s, shape box of half extents [10, 0, 10] (a sheet at the
//   effect's position: put it overhead), direction down, spread 20 deg, speed [0.5, 1] m/s,
//   inherit 0, mass 1,
//   colour [[0.9, 0.92, 1], [1, 1, 1]], alpha 0.9, size [0.03, 0.06] m,
//   colour_over_life [], alpha_over_life [[0, 0], [0.03, 0.9], [0.9, 0.9], [1, 0]] (melts),
//   size_over_life [], flicker 0,
//   gravity [0, -9.81, 0], drag 8 (a terminal fall of ~1.2 m/s), wind [0.5, 0, 0.2],
//   gust_amplitude 0.5, gust_frequency 0.2 Hz, lift 0, turbulence 0.15 m/s,
//   turbulence_scale 2 m, ground 0 m, ground_restitution 0, ground_friction 4,
//   rest_check 8 (flakes lying on the ground skip the fields, checked every 8th step),
//   max_particles 20000, blend alpha.
#include "effects/presets/emitter_effect.hpp"

namespace plume {

[[nodiscard]] EmitterEffectParameters snow_defaults();

}  // namespace plume
