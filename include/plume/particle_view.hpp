#pragma once
// A read-only view of one layer's live particles, as World::particles() hands them out:
// columns of `count` values, valid until the World next steps. Colour and size are empty
// where the layer has no such columns.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include <plume/blend_mode.hpp>
#include <plume/effect_handle.hpp>
#include <plume/sprite_shape.hpp>
#include <plume/trail_look.hpp>

namespace plume {

struct ParticleView {
  EffectHandle effect;
  std::string_view effect_name;  // "chimney"
  std::string_view layer_name;   // "sparks"
  BlendMode blend = BlendMode::alpha;
  std::size_t count = 0;
  std::span<const float> x, y, z;     // m
  std::span<const float> vx, vy, vz;  // m/s: draw at x + alpha dt v to interpolate (World::interpolation)
  std::span<const float> red, green, blue, alpha, size;
  std::span<const float> age;  // s lived; empty where the layer's particles do not age
  // Each particle's id, unique in its layer for the effect's whole run and in spawn order:
  // what a host keys trails or sounds by, since compaction moves particles between slots.
  std::span<const std::uint64_t> id;
  // The springs of a spring-mass effect (cloth, jello), as pairs of indices into the
  // columns above: springs[2k] and springs[2k + 1] are the ends of spring k. Empty for
  // effects without springs.
  std::span<const std::uint32_t> springs;
  // How the renderer stretches the layer's sprites along their velocity: each is drawn as
  // a streak over the path it covers in this many seconds (0: round sprites).
  float stretch = 0.0f;
  // The sprites' texture (sprite_shape.hpp), and whether the scene's light shades them,
  // with shadows they cast on one another (alpha layers; plume/light.hpp).
  SpriteShape sprite = SpriteShape::round;
  bool lit = false;
  // The ribbon the renderer draws behind each particle (length 0: none).
  TrailLook trail;
};

}  // namespace plume
