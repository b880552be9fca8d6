#include "effects/presets/snow_preset.hpp"

namespace plume {

EmitterEffectParameters snow_defaults() {
  EmitterEffectParameters p;
  p.rate = 300.0;
  p.lifetime = {14.0f, 16.0f};
  p.shape = BoxShape{{10.0f, 0.0f, 10.0f}};
  p.direction = {0.0f, -1.0f, 0.0f};
  p.spread = 20.0f;
  p.speed = {0.5f, 1.0f};
  p.colour = {{0.9f, 0.92f, 1.0f}, {1.0f, 1.0f, 1.0f}};
  p.alpha = 0.9f;
  p.size = {0.03f, 0.06f};
  p.alpha_over_life.add_key(0.0f, {0.0f}).add_key(0.03f, {0.9f}).add_key(0.9f, {0.9f}).add_key(1.0f, {0.0f});
  p.gravity = {0.0f, -9.81f, 0.0f};
  p.drag = 8.0f;
  p.wind = {0.5f, 0.0f, 0.2f};
  p.gust_amplitude = 0.5f;
  p.gust_frequency = 0.2f;
  p.turbulence = 0.15f;
  p.turbulence_scale = 2.0f;
  p.ground = 0.0f;
  p.ground_restitution = 0.0f;
  p.ground_friction = 4.0f;
  p.rest_check = 8;
  p.max_particles = 20000;
  p.blend = BlendMode::alpha;
  return p;
}

}  // namespace plume
