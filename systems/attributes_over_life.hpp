#pragma once
// How a particle looks as it ages, evaluated in the step right after ageing: colour from a
// ramp, alpha and size from curves over normalised age, and flicker. Each part left empty
// keeps what the emitter gave the particle at spawn, so a spark keeps its shell's colour
// while its alpha fades.
#include <cstddef>
#include <cstdint>

#include "systems/life_curve.hpp"

namespace plume {

// Flames flicker: the alpha curve's value is scaled by 1 - a (1 + n(r age + phase)) / 2,
// with n a smooth noise in [-1, 1) (lattice_noise.hpp) and each particle's phase hashed from
// its serial, so neighbours flicker out of step. Flicker needs an alpha curve to scale: on
// last step's alpha it would compound.
struct Flicker {
  float amount = 0.0f;  // a in [0, 1]: 0 none, 1 down to fully transparent
  float rate = 8.0f;    // r, noise cells per second of age
};

struct AttributesOverLife {
  ColourRamp colour;  // red, green, blue over normalised age
  LifeCurve alpha;
  LifeCurve size;     // world-space diameter, metres
  Flicker flicker;

  [[nodiscard]] bool needs_colour() const noexcept { return !colour.empty() || !alpha.empty() || flicker.amount > 0.0f; }
  [[nodiscard]] bool needs_size() const noexcept { return !size.empty(); }
};

// The columns of a run of n particles that ageing and the look read and write.
struct LifeColumns {
  std::size_t n = 0;
  float* age = nullptr;
  const float* lifetime = nullptr;
  std::uint8_t* dying = nullptr;  // kill marks (ParticlePool::marks)
  const std::uint64_t* serial = nullptr;
  float* red = nullptr;    // null when the pool has no colour
  float* green = nullptr;
  float* blue = nullptr;
  float* alpha = nullptr;
  float* size = nullptr;   // null when the pool has no size
};

// age += h, and a particle whose age reaches its lifetime is marked to die. `normalised`,
// unless null (no look this step), receives min(age / lifetime, 1) for the look.
void age_particles(const LifeColumns& c, float h, float* normalised) noexcept;

// normalised[i] = min(age / lifetime, 1), as age_particles gives it, without ageing.
void normalise_ages(const LifeColumns& c, float* normalised) noexcept;

// Applies the look to the particles from their normalised ages.
void apply_attributes_over_life(const AttributesOverLife& look, const LifeColumns& c,
                                const float* normalised) noexcept;

}  // namespace plume
