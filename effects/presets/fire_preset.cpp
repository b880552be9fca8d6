#include "effects/presets/fire_preset.hpp"

namespace plume {

EmitterEffectParameters fire_defaults() {
  EmitterEffectParameters p;
  p.rate = 400.0;
  p.lifetime = {0.4f, 0.9f};
  p.shape = DiscShape{0.3f, {0.0f, 1.0f, 0.0f}};
  p.spread = 10.0f;
  p.speed = {0.5f, 1.0f};
  p.colour = {{1.0f, 0.95f, 0.7f}, {1.0f, 0.95f, 0.7f}};
  p.size = {0.25f, 0.4f};
  p.colour_over_life.add_key(0.0f, {1.0f, 0.95f, 0.7f})
      .add_key(0.25f, {1.0f, 0.7f, 0.2f})
      .add_key(0.6f, {0.9f, 0.25f, 0.05f})
      .add_key(1.0f, {0.15f, 0.05f, 0.03f});
  p.alpha_over_life.add_key(0.0f, {1.0f}).add_key(0.7f, {0.8f}).add_key(1.0f, {0.0f});
  p.size_over_life.add_key(0.0f, {0.35f}).add_key(0.4f, {0.3f}).add_key(1.0f, {0.1f});
  p.flicker = 0.4f;
  p.flicker_rate = 10.0f;
  p.drag = 2.0f;
  p.lift = 6.0f;
  p.cooling_time = 0.6f;
  p.turbulence = 0.6f;
  p.turbulence_scale = 0.4f;
  p.max_particles = 5000;
  p.blend = BlendMode::additive;
  p.sprite = SpriteShape::flame;
  return p;
}

}  // namespace plume
