#pragma once
// What a new particle is besides where and how fast: how long it lives, its colour and
// size at birth, and its mass. Lifetime and size are uniform in their ranges; the colour
// is uniform on the line from colour_from to colour_to (one random number, so a range of
// greys stays grey).
#include "core/vec3.hpp"
#include "emitters/float_range.hpp"

namespace plume {

struct SpawnAttributes {
  FloatRange lifetime{1.0f, 1.0f};  // seconds, lo > 0
  Vec3f colour_from{1.0f, 1.0f, 1.0f};
  Vec3f colour_to{1.0f, 1.0f, 1.0f};
  float alpha = 1.0f;
  FloatRange size{0.1f, 0.1f};  // world-space diameter, metres
  float mass = 1.0f;            // kg, > 0
};

}  // namespace plume
