#pragma once
// What one frame draws, as read-only views: the camera, every pool with its blend mode and
// its springs, and the planes to draw faintly as ground.
#include <span>

#include "core/forces/spring_set.hpp"
#include "core/particle_pool.hpp"
#include "core/plane_collider.hpp"
#include "plume/blend_mode.hpp"
#include "plume/camera.hpp"

namespace plume {

struct SpriteLayer {
  const ParticlePool* pool = nullptr;
  BlendMode blend = BlendMode::alpha;
  // Drawn as lines between their particles where not null or empty, so a cloth or a jello
  // reads as a surface or a body and not a cloud of points.
  const SpringSet* springs = nullptr;
};

struct RenderScene {
  Camera camera;
  std::span<const SpriteLayer> layers;
  std::span<const Plane> grounds;
};

}  // namespace plume
