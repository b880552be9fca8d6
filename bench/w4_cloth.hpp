#pragma once
// DESIGN's W4 cloth: a side x side cloth (64 for the headline) of 1 g particles 5 cm apart,
// hanging in the x-y plane from its two top corners, with stretch (10,000 N/m, 1 N s/m),
// shear (1000, 0.5) and bend (100, 0.1) springs under gravity, stepped at dt = 1/60 s.
// It starts flat at rest length; gravity makes the top edge sag between the pins and the
// sheet swing. Its fastest spring mode, about 1e4 rad/s, puts the explicit methods' limits
// between 1e-4 s and 4e-4 s: 1/60 s is far beyond them, and within reach of implicit Euler.
#include <cstdint>

#include "systems/cloth.hpp"
#include "systems/spring_mesh.hpp"

namespace plume::bench {

inline constexpr double kW4Step = 1.0 / 60.0;

inline ClothDescription w4_cloth_description(std::uint32_t side) {
  ClothDescription c;
  c.width = side;
  c.height = side;
  c.spacing = 0.05f;
  c.particle_mass = 0.001f;
  c.origin = {0.0f, 2.0f, 0.0f};
  c.across = {1.0f, 0.0f, 0.0f};
  c.down = {0.0f, -1.0f, 0.0f};
  c.stretch = {10000.0f, 1.0f};
  c.shear = {1000.0f, 0.5f};
  c.bend = {100.0f, 0.1f};
  c.pinned_corners = {ClothCorner::top_left, ClothCorner::top_right};
  return c;
}

inline ParticleSystem w4_cloth(std::uint32_t side) {
  ParticleModel model;
  model.forces = {Gravity{}};
  return make_spring_system(make_cloth(w4_cloth_description(side)), std::move(model));
}

}  // namespace plume::bench
