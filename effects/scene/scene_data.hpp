#pragma once
// A scene: the effects to build and the settings to step them with, read from JSON.
//   {"fps": 60, "substeps": 4, "duration": 10, "integrator": "symplectic_euler", "seed": 1,
//    "threads": 0, "camera": {...}, "light": {...}, "forces": [...], "planes": [...],
//    "colliders": [...], "collision_events": {"budget": 1024},
//    "guard": {"on_fault": "stop", "max_position": 1e6, "max_speed": 1e5}, "effects": [...]}
// Every key is optional (the defaults are the member initialisers below); unknown keys
// are rejected at every level, and comments are allowed. The step is "dt" seconds, or
// 1 / (fps x substeps); the length is "steps", or "duration" seconds. Forces and planes
// given here act on every effect, before the effect's own (physics_parsers.hpp,
// particles_effect.hpp, the presets). Any problem throws a SceneError naming the file and
// the JSON path.
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include <plume/camera.hpp>
#include <plume/light.hpp>

#include "core/colliders/collider.hpp"
#include "core/forces/force_field.hpp"
#include "core/integrator.hpp"
#include "core/plane_collider.hpp"
#include "effects/scene/effect_spec.hpp"
#include "effects/world/fault_policy.hpp"

namespace plume {

struct SceneData {
  double dt = 1.0 / 240.0;  // seconds per step, finite and > 0
  double fps = 60.0;        // frames per second a renderer or game loop advances by
  Integrator integrator = Integrator::symplectic_euler;
  std::uint64_t seed = 1;
  // Threads the plume program runs with unless told otherwise (0: all cores). An embedding
  // host chooses its own through WorldOptions.
  int threads = 0;
  std::uint64_t steps = 240;  // what `plume simulate` runs unless told otherwise
  Camera camera;              // kept for the renderer
  Light light;                // the renderer's, for lit smoke
  std::vector<ForceField> forces;
  std::vector<Plane> planes;
  std::vector<Collider> colliders;  // after the planes (collider_parsers.hpp)
  FaultPolicy guard;  // what the numerical guard does with a particle gone bad
  // Impacts on colliders the World reports per step (World::collisions); 0: none.
  std::size_t collision_events = 0;
  std::vector<EffectSpec> effects;  // names unique
};

// Reads a scene from JSON text; `source_name` names it in error messages.
SceneData parse_scene_data(std::string_view text, std::string_view source_name);

// An effect of `type` with every parameter at its default, for a scene made in code:
//   SceneData scene;  // every setting at its default too
//   scene.effects.push_back(describe_effect_spec("smoke", "chimney"));
// An empty name gives "<type>0". Throws SceneError for an unknown type or a bad name, and
// for "particles", which needs a source no default gives.
EffectSpec describe_effect_spec(std::string_view type, std::string_view name = {});

// Reads a scene file. An unreadable file throws SceneError
// `cannot read scene file "x.json": No such file or directory`.
SceneData load_scene_data(const std::filesystem::path& path);

}  // namespace plume
