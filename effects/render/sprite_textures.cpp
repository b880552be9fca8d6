#include "effects/render/sprite_textures.hpp"

#include <algorithm>
#include <cmath>

#include "core/lattice_noise.hpp"

namespace plume {
namespace {

// Flame frames step this far along the noise's time axis; the lattice wraps after them all.
constexpr float kFrameStep = 0.5f;
constexpr std::int32_t kTimePeriod = static_cast<std::int32_t>(kFlameFrames * kFrameStep);

// Value noise in [-1, 1) at (x, y, t), trilinear in the quintic fade; t's lattice wraps
// every kTimePeriod cells.
float value_noise_3d(float x, float y, float t, std::uint32_t seed) {
  const LatticeCell cx = lattice_cell(x), cy = lattice_cell(y), ct = lattice_cell(t);
  const float fx = quintic_fade(cx.offset), fy = quintic_fade(cy.offset), ft = quintic_fade(ct.offset);
  const auto value = [&](std::int32_t i, std::int32_t j, std::int32_t k) {
    const std::int32_t wrapped = ((k % kTimePeriod) + kTimePeriod) % kTimePeriod;
    const std::uint32_t h = static_cast<std::uint32_t>(i) * kLatticeX + static_cast<std::uint32_t>(j) * kLatticeY +
                            static_cast<std::uint32_t>(wrapped) * kLatticeZ + seed;
    return hash_to_signed_unit(hash32(h));
  };
  const auto lerp = [](float a, float b, float f) { return a + f * (b - a); };
  float along_t[2];
  for (int dk = 0; dk < 2; ++dk) {
    const std::int32_t k = ct.index + dk;
    const float bottom = lerp(value(cx.index, cy.index, k), value(cx.index + 1, cy.index, k), fx);
    const float top = lerp(value(cx.index, cy.index + 1, k), value(cx.index + 1, cy.index + 1, k), fx);
    along_t[dk] = lerp(bottom, top, fy);
  }
  return lerp(along_t[0], along_t[1], ft);
}

// Three octaves, each twice the frequency and half the weight: in [-1, 1).
float fbm(float x, float y, float t, std::uint32_t seed) {
  return (4.0f * value_noise_3d(x, y, t, seed) + 2.0f * value_noise_3d(2.0f * x, 2.0f * y, t, seed + 1) +
          value_noise_3d(4.0f * x, 4.0f * y, t, seed + 2)) /
         7.0f;
}

float puff(float u, float v, int variant) {
  const float r2 = u * u + v * v;
  if (r2 >= 1.0f) return 0.0f;
  const float falloff = (1.0f - r2) * (1.0f - r2);
  const float offset = 17.0f * static_cast<float>(variant);
  const float m = 0.5f + 0.5f * fbm(2.5f * u + offset, 2.5f * v, 0.0f, 0x5eedu);
  return falloff * (0.3f + 0.7f * m);
}

float flame(float u, float v, int frame) {
  const float r2 = u * u + v * v;
  if (r2 >= 1.0f) return 0.0f;
  const float t = kFrameStep * static_cast<float>(frame);
  const float height = 0.5f * (v + 1.0f);  // 0 at the bottom, 1 at the top
  const float sway = 0.25f * height * value_noise_3d(0.0f, 1.5f * v, t, 0xf1a3u);
  const float x = (u - sway) / 0.5f;
  const float centre = -0.35f;
  const float y = (v - centre) / (v < centre ? 0.55f : 1.25f);
  const float body = std::max(0.0f, 1.0f - (x * x + y * y));
  const float erosion = std::clamp(1.0f - height * (0.9f - 0.9f * fbm(3.0f * u, 3.0f * v - 2.0f * t, t, 0xf1a4u)), 0.0f, 1.0f);
  return std::clamp(body * erosion * (1.0f - r2) * 1.6f, 0.0f, 1.0f);
}

}  // namespace

SpriteTextures make_sprite_textures() {
  SpriteTextures textures;
  textures.layers = kPuffVariants + kFlameFrames;
  const int side = textures.side;
  textures.texels.resize(static_cast<std::size_t>(textures.layers) * static_cast<std::size_t>(side * side));
  std::uint8_t* out = textures.texels.data();
  for (int l = 0; l < textures.layers; ++l) {
    for (int row = 0; row < side; ++row) {
      const float v = 1.0f - 2.0f * (static_cast<float>(row) + 0.5f) / static_cast<float>(side);
      for (int column = 0; column < side; ++column) {
        const float u = 2.0f * (static_cast<float>(column) + 0.5f) / static_cast<float>(side) - 1.0f;
        const float a = l < kPuffVariants ? puff(u, v, l) : flame(u, v, l - kPuffVariants);
        *out++ = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(a, 0.0f, 1.0f)));
      }
    }
  }
  return textures;
}

float sprite_layer(SpriteShape shape, std::uint64_t id, float age) {
  switch (shape) {
    case SpriteShape::round:
      return 0.0f;
    case SpriteShape::puff:
      return static_cast<float>(1 + id % kPuffVariants);
    case SpriteShape::flame: {
      const auto step = static_cast<std::uint64_t>(std::max(0.0f, age) * kFlameFramesPerSecond);
      return static_cast<float>(1 + kPuffVariants + (3 * id + step) % kFlameFrames);
    }
  }
  return 0.0f;
}

}  // namespace plume
