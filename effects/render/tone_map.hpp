#pragma once
// The filmic tone map a final frame leaves its float target through: Narkowicz's fit of
// the ACES reference rendering transform (2015),
//
//   f(x) = clamp( x (a x + b) / (x (c x + d) + e), 0, 1 ),  a 2.51, b 0.03, c 2.43, d 0.59, e 0.14,
//
// applied to each channel of exposure * (colour + bloom). f(0) = 0; f rises on x >= 0
// (f' has the sign of 1.408 x^2 + 0.7028 x + 0.0042 > 0) and reaches 1 at x ~ 7.24, so
// additive light that sums past 1 rolls off into white instead of clipping, while
// colours from 0.1 to 0.5, where Plume's palettes live, keep within 0.03 of themselves.
// The same expression is written once more in GLSL (post_shaders.hpp); the tests hold
// the two to one another through the pixels.
#include <algorithm>

namespace plume {

struct FilmicCurve {
  static constexpr float a = 2.51f;
  static constexpr float b = 0.03f;
  static constexpr float c = 2.43f;
  static constexpr float d = 0.59f;
  static constexpr float e = 0.14f;
};

[[nodiscard]] inline float filmic_tone_map(float x) noexcept {
  using F = FilmicCurve;
  x = std::max(x, 0.0f);
  return std::clamp(x * (F::a * x + F::b) / (x * (F::c * x + F::d) + F::e), 0.0f, 1.0f);
}

}  // namespace plume
