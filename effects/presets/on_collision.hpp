#pragma once
// An emitter preset's "on_collision": what its particles do when they hit a collider or plane at
// min_speed or faster, and the splash they throw up:
//   "on_collision": {"spawn": "splash", "count": 4, "speed": [1, 2], "spread": 60,
//                    "min_speed": 1, "kill": true, "stick": false,
//                    "lifetime": [0.3, 0.5], "size": [0.03, 0.05], "colour": [0.8, 0.9, 1],
//                    "alpha": 1, "alpha_over_life": [], "drag": 0, "budget": 1024,
//                    "max_particles": 10000}
// kill: the particle dies on impact; stick: it stops dead and stays where it landed (until
// its lifetime ends). count children per impact (0: none) go into a layer of their own,
// named by "spawn", flying off along the surface normal within "spread" degrees
// (emitters/impact_burst.hpp), under the preset's gravity and their own drag f = -k v; at
// most "budget" impacts a step spawn, in pool order (impacts past it still kill or stick).
// Every key is optional; the defaults are the member initialisers below.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "effects/presets/layer_blueprint.hpp"
#include "effects/scene/json_reader.hpp"
#include "effects/scene/parameter_values.hpp"
#include "emitters/impact_burst.hpp"
#include "systems/life_curve.hpp"

namespace plume {

struct OnCollision {
  std::string spawn = "splash";
  std::uint32_t count = 0;
  FloatRange speed{1.0f, 2.0f};
  float spread = 60.0f;
  float min_speed = 0.0f;
  bool kill = false;
  bool stick = false;
  FloatRange lifetime{0.3f, 0.5f};
  FloatRange size{0.03f, 0.05f};
  ColourRange colour;
  float alpha = 1.0f;
  LifeCurve alpha_over_life;
  float drag = 0.0f;
  std::uint64_t budget = 1024;
  std::uint64_t max_particles = 10000;
};

// Reads "on_collision": an object as above, or null for none. Bad keys and values fail with
// their JSON path.
std::optional<OnCollision> on_collision(const JsonNode& node);
nlohmann::ordered_json to_json_value(const std::optional<OnCollision>& value);

// Makes layers[parent] react to impacts as `reaction` says and, for count > 0, appends the
// children's layer it bursts into (under `gravity` and the context's shared forces).
void add_on_collision(std::vector<LayerBlueprint>& layers, std::size_t parent, const OnCollision& reaction,
                      const Vec3f& gravity, const BlueprintContext& context);

}  // namespace plume
