#pragma once
// The "fire" preset: short-lived flames that shoot up on strong buoyancy, glow white-yellow,
// redden and darken as they cool, flicker, and shrink away; drawn additively. Parameters
// (emitter_effect.hpp) and their defaults:
//   rate 400 /s, lifetime [0.4, 0.9] s, shape disc of radius 0.3 facing up,
//   direction up, spread 10 deg, speed [0.5, 1] m/s, inherit 0, mass 1,
//   colour [1, 0.95, 0.7], alpha 1, size [0.25, 0.4] m,
//   colour_over_life [[0, 1, 0.95, 0.7], [0.25, 1, 0.7, 0.2], [0.6, 0.9, 0.25, 0.05],
//                     [1, 0.15, 0.05, 0.03]]   (white-yellow, orange, red, dark),
//   alpha_over_life [[0, 1], [0.7, 0.8], [1, 0]], size_over_life [[0, 0.35], [0.4, 0.3], [1, 0.1]],
//   flicker 0.4, flicker_rate 10,
//   gravity [0, 0, 0], drag 2, wind [0, 0, 0], no gusts, lift 6 m/s^2, cooling_time 0.6 s,
//   turbulence 0.6 m/s, turbulence_scale 0.4 m, ground null, max_particles 5000,
//   blend additive, sprite flame (a flickering flipbook), lit false.
#include "effects/presets/emitter_effect.hpp"

namespace plume {

[[nodiscard]] EmitterEffectParameters fire_defaults();

}  // namespace plume
