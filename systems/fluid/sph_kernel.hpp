#pragma once
// The cubic B-spline smoothing kernel of SPH (Monaghan 1992) in 3D, with smoothing length h
// and support 2h: with q = r / h,
//   W(r)  = 1/(pi h^3) * (1 - 3/2 q^2 + 3/4 q^3)   for q < 1
//                      * 1/4 (2 - q)^3              for 1 <= q < 2,   0 beyond;
//   W'(r) = 1/(pi h^4) * (-3 q + 9/4 q^2)           for q < 1
//                      * -3/4 (2 - q)^2             for 1 <= q < 2.
// W integrates to 1, and on a cubic lattice of spacing h its sum times h^3 is 1.0000 (the
// lattice's neighbours at 1, sqrt 2 and sqrt 3 spacings), which is why the fluid sets
// h = spacing: a block laid out on the lattice starts at its rest density.
#include <numbers>

namespace plume {

struct CubicSplineKernel {
  float h = 0.1f;

  [[nodiscard]] float support() const noexcept { return 2.0f * h; }

  [[nodiscard]] float value(float r) const noexcept {
    const float q = r / h, s = 1.0f / (std::numbers::pi_v<float> * h * h * h);
    if (q < 1.0f) return s * (1.0f - 1.5f * q * q + 0.75f * q * q * q);
    if (q < 2.0f) return s * 0.25f * (2.0f - q) * (2.0f - q) * (2.0f - q);
    return 0.0f;
  }

  // dW/dr, never positive.
  [[nodiscard]] float slope(float r) const noexcept {
    const float q = r / h, s = 1.0f / (std::numbers::pi_v<float> * h * h * h * h);
    if (q < 1.0f) return s * (-3.0f * q + 2.25f * q * q);
    if (q < 2.0f) return s * -0.75f * (2.0f - q) * (2.0f - q);
    return 0.0f;
  }
};

}  // namespace plume
