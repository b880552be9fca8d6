#pragma once
// Procedural sprite textures, made when the renderer starts (no assets): a few noisy smoke
// puffs and a looping flipbook of flickering flames, as the layers of one 8-bit texture
// array, each texel the share of the sprite's light (and opacity) at that spot.
//
// On the sprite's square, q = (u, v) in [-1, 1]^2, v up, r = |q|:
//   puff   (1 - r^2)^2 (0.3 + 0.7 m),  m = 0.5 + 0.5 fbm(2.5 q + offset of the variant)
//          the round sprite's falloff eaten into by three octaves of value noise, so a
//          puff thins towards its rim on average, is 0 at and beyond r = 1, and no two
//          variants share their billows;
//   flame  a teardrop: an ellipse about (0, -0.35), 0.5 wide and 0.55 high below its
//          centre, 1.25 high above it, its axis swaying by 0.25 (v + 1) / 2 noise(v, t) and
//          its top eroded by noise, times (1 - r^2) so it too is 0 at the rim.
// Value noise (core/lattice_noise.hpp's hash and quintic fade) in three dimensions, the
// third the flipbook's time: the flame's frames step 0.5 lattice cells along it and the
// lattice wraps after kFlameFrames of them, so the loop has no seam.
#include <cstdint>
#include <span>
#include <vector>

#include <plume/sprite_shape.hpp>

namespace plume {

inline constexpr int kSpriteSide = 64;   // texels a side: a big smoke sprite is magnified, smoothly
inline constexpr int kPuffVariants = 4;
inline constexpr int kFlameFrames = 8;
inline constexpr float kFlameFramesPerSecond = 12.0f;  // of particle age

struct SpriteTextures {
  int side = kSpriteSide;
  int layers = 0;
  std::vector<std::uint8_t> texels;  // layer after layer, rows top (v = 1) to bottom

  [[nodiscard]] std::span<const std::uint8_t> layer(int l) const {
    const auto size = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
    return {texels.data() + static_cast<std::size_t>(l) * size, size};
  }
};

// The puff variants (layers 0 .. kPuffVariants - 1), then the flame frames.
SpriteTextures make_sprite_textures();

// The layer a particle draws with, plus one (0: the round falloff, no texture): a puff
// variant by its id; a flame frame by its id (so neighbours flicker out of step) and
// kFlameFramesPerSecond of its age.
float sprite_layer(SpriteShape shape, std::uint64_t id, float age);

}  // namespace plume
