#pragma once
// A value that changes over a particle's life: piecewise linear in the normalised age
// u = age / lifetime in [0, 1], through up to kMaxLifeCurveKeys keys (u_k, v_k) with u_k
// strictly increasing. Before the first key it holds v_0, after the last v_last.
//
// Evaluated branch-free as a telescoping sum of clamped ramps,
//   v(u) = v_0 + sum_k clamp((u - u_k) / (u_{k+1} - u_k), 0, 1) (v_{k+1} - v_k),
// since for u in segment j every earlier ramp is 1 and every later one 0. One pass over a
// run of particles per segment, each a short loop that vectorises.
#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>

namespace plume {

inline constexpr std::size_t kMaxLifeCurveKeys = 8;

template <std::size_t kChannels>
class PiecewiseLinear {
 public:
  using Value = std::array<float, kChannels>;

  PiecewiseLinear() = default;
  // Throws std::invalid_argument when `at` is outside [0, 1], not after the previous key,
  // or the curve is full.
  PiecewiseLinear& add_key(float at, const Value& value) {
    if (!(at >= 0.0f && at <= 1.0f)) throw std::invalid_argument("a life curve key must lie in [0, 1]");
    if (count_ == kMaxLifeCurveKeys) throw std::invalid_argument("a life curve holds at most 8 keys");
    if (count_ > 0 && !(at > at_[count_ - 1])) {
      throw std::invalid_argument("life curve keys must come in increasing order of age");
    }
    at_[count_] = at;
    value_[count_] = value;
    ++count_;
    return *this;
  }

  [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] float at(std::size_t k) const noexcept { return at_[k]; }
  [[nodiscard]] const Value& value(std::size_t k) const noexcept { return value_[k]; }

  // The curve at one normalised age (for checks; kernels use evaluate()).
  [[nodiscard]] Value operator()(float u) const noexcept {
    Value out = value_[0];
    for (std::size_t k = 0; k + 1 < count_; ++k) {
      const float w = std::clamp((u - at_[k]) / (at_[k + 1] - at_[k]), 0.0f, 1.0f);
      for (std::size_t c = 0; c < kChannels; ++c) out[c] += w * (value_[k + 1][c] - value_[k][c]);
    }
    return out;
  }

  // out[c][i] = v(u[i])[c] for i < n. The curve must not be empty.
  void evaluate(std::size_t n, const float* __restrict u, float* const (&out)[kChannels]) const noexcept {
    for (std::size_t c = 0; c < kChannels; ++c) std::fill(out[c], out[c] + n, value_[0][c]);
    for (std::size_t k = 0; k + 1 < count_; ++k) {
      // Locals: the stores below could alias members, never locals.
      const float start = at_[k], inv_span = 1.0f / (at_[k + 1] - at_[k]);
      for (std::size_t c = 0; c < kChannels; ++c) {
        const float rise = value_[k + 1][c] - value_[k][c];
        float* __restrict o = out[c];
        for (std::size_t i = 0; i < n; ++i) {
          o[i] += std::min(std::max((u[i] - start) * inv_span, 0.0f), 1.0f) * rise;
        }
      }
    }
  }

 private:
  std::size_t count_ = 0;
  std::array<float, kMaxLifeCurveKeys> at_{};
  std::array<Value, kMaxLifeCurveKeys> value_{};
};

using LifeCurve = PiecewiseLinear<1>;   // alpha, size
using ColourRamp = PiecewiseLinear<3>;  // red, green, blue

}  // namespace plume
