#include "systems/attributes_over_life.hpp"

#include <algorithm>

#include "core/lattice_noise.hpp"

namespace plume {

void age_particles(const LifeColumns& c, float h, float* __restrict normalised) noexcept {
  float* __restrict age = c.age;
  const float* __restrict lifetime = c.lifetime;
  std::uint8_t* __restrict dying = c.dying;
  const std::size_t n = c.n;  // a local: a store through the byte marks could alias c.n
  for (std::size_t i = 0; i < n; ++i) {
    const float a = age[i] + h;
    age[i] = a;
    dying[i] |= a >= lifetime[i] ? 1 : 0;
  }
  if (normalised != nullptr) normalise_ages(c, normalised);
}

void normalise_ages(const LifeColumns& c, float* __restrict normalised) noexcept {
  const float* __restrict age = c.age;
  const float* __restrict lifetime = c.lifetime;
  const std::size_t n = c.n;
  for (std::size_t i = 0; i < n; ++i) normalised[i] = std::min(age[i] / lifetime[i], 1.0f);
}

namespace {

void flicker(const Flicker& f, std::size_t n, const float* __restrict age, const std::uint64_t* __restrict serial,
             float* __restrict alpha) noexcept {
  const float half = 0.5f * f.amount, rate = f.rate;
  for (std::size_t i = 0; i < n; ++i) {
    // A phase in [0, 256) noise cells: far enough apart that particles never flicker alike.
    const float phase = static_cast<float>(hash32(static_cast<std::uint32_t>(serial[i])) >> 24);
    const float noise = value_noise_1d(age[i] * rate + phase, 0x9e3779b9u);
    alpha[i] *= 1.0f - half * (1.0f + noise);
  }
}

}  // namespace

void apply_attributes_over_life(const AttributesOverLife& look, const LifeColumns& c,
                                const float* normalised) noexcept {
  if (!look.colour.empty()) {
    float* const rgb[3] = {c.red, c.green, c.blue};
    look.colour.evaluate(c.n, normalised, rgb);
  }
  if (!look.alpha.empty()) {
    float* const alpha[1] = {c.alpha};
    look.alpha.evaluate(c.n, normalised, alpha);
  }
  if (look.flicker.amount > 0.0f) flicker(look.flicker, c.n, c.age, c.serial, c.alpha);
  if (!look.size.empty()) {
    float* const size[1] = {c.size};
    look.size.evaluate(c.n, normalised, size);
  }
}

}  // namespace plume
