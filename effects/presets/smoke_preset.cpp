#include "effects/presets/smoke_preset.hpp"

namespace plume {

EmitterEffectParameters smoke_defaults() {
  EmitterEffectParameters p;
  p.rate = 60.0;
  p.lifetime = {4.0f, 6.0f};
  p.shape = DiscShape{0.25f, {0.0f, 1.0f, 0.0f}};
  p.spread = 15.0f;
  p.speed = {0.3f, 0.6f};
  p.colour = {{0.35f, 0.35f, 0.35f}, {0.55f, 0.55f, 0.55f}};
  p.alpha = 0.0f;
  p.size = {0.3f, 0.5f};
  p.alpha_over_life.add_key(0.0f, {0.0f}).add_key(0.1f, {0.45f}).add_key(1.0f, {0.0f});
  p.size_over_life.add_key(0.0f, {0.4f}).add_key(1.0f, {2.5f});
  p.drag = 0.8f;
  p.wind = {0.3f, 0.0f, 0.0f};
  p.lift = 1.2f;
  p.cooling_time = 2.5f;
  p.turbulence = 0.5f;
  p.turbulence_scale = 1.5f;
  p.max_particles = 20000;
  p.blend = BlendMode::alpha;
  p.sprite = SpriteShape::puff;
  p.lit = true;
  return p;
}

}  // namespace plume
