#pragma once
// The one directional light that shades smoke (and layers marked lit): a scene file's
// "light", {"direction": [x, y, z], "intensity": I, "ambient": A, "shadow_opacity": k}.
// A lit sprite's colour is multiplied by A + I T, T its transmittance towards the light
// through the other lit sprites (effects/render/shadow_grid.hpp); k scales their optical
// depth (1: a sprite blocks the light it covers). --quality draft leaves sprites unlit.
#include <plume/float3.hpp>

namespace plume {

struct Light {
  Float3 direction{-0.35f, 0.8f, 0.5f};  // towards the light, any length
  float intensity = 1.0f;
  float ambient = 0.35f;
  float shadow_opacity = 1.0f;
};

}  // namespace plume
