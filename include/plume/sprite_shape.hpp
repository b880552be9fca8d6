#pragma once
// The shape of a layer's sprites: the renderer's soft round falloff, a noisy smoke puff (one
// of a few variants, chosen by particle), or a flickering flame (a looping flipbook whose
// frame follows the particle's age). The textures are made when the renderer starts.
#include <string_view>

namespace plume {

enum class SpriteShape { round, puff, flame };

constexpr std::string_view name(SpriteShape s) {
  return s == SpriteShape::round ? "round" : s == SpriteShape::puff ? "puff" : "flame";
}

}  // namespace plume
