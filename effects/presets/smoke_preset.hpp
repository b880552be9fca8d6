#pragma once
// The "smoke" preset: grey puffs that rise on buoyancy as they cool, drift with the wind,
// curl in turbulence, and grow and fade as they age. Parameters (emitter_effect.hpp) and
// their defaults:
//   rate 60 /s, lifetime [4, 6] s, shape disc of radius 0.25 facing up,
//   direction up, spread 15 deg, speed [0.3, 0.6] m/s, inherit 0, mass 1,
//   colour [[0.35, 0.35, 0.35], [0.55, 0.55, 0.55]], alpha 0, size [0.3, 0.5] m,
//   colour_over_life [], alpha_over_life [[0, 0], [0.1, 0.45], [1, 0]] (fades in, then out),
//   size_over_life [[0, 0.4], [1, 2.5]] (spreads as it rises), flicker 0,
//   gravity [0, 0, 0] (lift is net of it), drag 0.8, wind [0.3, 0, 0], no gusts,
//   lift 1.2 m/s^2, cooling_time 2.5 s, turbulence 0.5 m/s, turbulence_scale 1.5 m,
//   ground null, max_particles 20000, blend alpha, sprite puff, lit true (shaded by the
//   scene's light, with self-shadowing).
#include "effects/presets/emitter_effect.hpp"

namespace plume {

[[nodiscard]] EmitterEffectParameters smoke_defaults();

}  // namespace plume
