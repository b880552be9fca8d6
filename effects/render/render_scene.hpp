#pragma once
// What one frame draws, as the public read-only views: the camera, every layer of live
// particles with its blend mode and its springs (a cloth or a jello is drawn as the lit
// surface its springs close, so it reads as a sheet or a body, not a cloud of points), the
// planes to draw faintly as ground, and the colliders' surfaces, lit as the spring meshes are.
#include <span>

#include <plume/camera.hpp>
#include <plume/collider_view.hpp>
#include <plume/light.hpp>
#include <plume/particle_view.hpp>
#include <plume/plane_view.hpp>
#include <plume/world.hpp>

namespace plume {

struct RenderScene {
  Camera camera;
  std::span<const ParticleView> layers;
  std::span<const PlaneView> grounds;
  Light light{};  // for lit layers
  std::span<const ColliderView> colliders{};
};

// A World's frame after its last step, seen by the scene's camera.
inline RenderScene render_scene_of(const World& world) {
  return {world.camera(), world.particles(), world.planes(), world.light(), world.colliders()};
}

}  // namespace plume
