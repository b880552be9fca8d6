#pragma once
// A World's frame as the renderer takes it: every allocated pool of every effect, in scene
// and layer order, with its effect's blend mode and its springs, and the distinct planes
// the effects collide with (the scene's and their own) as grounds.
#include <vector>

#include "effects/render/render_scene.hpp"
#include "effects/world/world.hpp"

namespace plume {

// Fills `layers` and `grounds` (cleared first; their capacity is kept, so a frame loop
// allocates only while they grow) and returns the view of them with the world's camera.
RenderScene world_render_scene(const World& world, std::vector<SpriteLayer>& layers, std::vector<Plane>& grounds);

}  // namespace plume
