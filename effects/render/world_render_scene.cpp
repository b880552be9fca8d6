#include "effects/render/world_render_scene.hpp"

#include <algorithm>

namespace plume {
namespace {

bool same_plane(const Plane& a, const Plane& b) { return a.point == b.point && a.normal == b.normal; }

void add_grounds(const ParticleModel& model, std::vector<Plane>& grounds) {
  for (const Plane& plane : model.planes) {
    const bool known =
        std::any_of(grounds.begin(), grounds.end(), [&](const Plane& g) { return same_plane(g, plane); });
    if (!known) grounds.push_back(plane);
  }
}

}  // namespace

RenderScene world_render_scene(const World& world, std::vector<SpriteLayer>& layers, std::vector<Plane>& grounds) {
  layers.clear();
  grounds.clear();
  for (const Effect& effect : world.effects()) {
    for (const EffectLayer& layer : effect.layers()) {
      // A layer's planes are known before its pool is: the ground shows from the first frame.
      add_grounds(layer.system ? layer.system->model() : layer.blueprint.model, grounds);
      if (!layer.system) continue;
      const SpringSet& springs = layer.system->model().springs;
      layers.push_back({&layer.system->pool(), effect.blend(), springs.empty() ? nullptr : &springs});
    }
  }
  return {world.camera(), layers, grounds};
}

}  // namespace plume
