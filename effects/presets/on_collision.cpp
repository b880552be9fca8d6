#include "effects/presets/on_collision.hpp"

#include <algorithm>

#include "effects/presets/shared_forces.hpp"

namespace plume {
namespace {

bool boolean(const JsonNode& node) {
  if (!node.value().is_boolean()) node.fail("expected true or false, got " + node.describe());
  return node.value().get<bool>();
}

std::uint32_t children_per_impact(const JsonNode& node) {
  const std::uint64_t n = node.unsigned_integer();
  if (n > 1'000'000) node.fail("expected at most 1000000 children per impact, got " + node.describe());
  return static_cast<std::uint32_t>(n);
}

// Off the surface: a cone wider than a hemisphere would throw children into the solid.
float surface_spread(const JsonNode& node) {
  const float degrees = node.non_negative_real();
  if (degrees > 90.0f) node.fail("expected a spread in [0, 90] degrees about the surface normal, got " + node.describe());
  return degrees;
}

std::uint64_t impact_budget(const JsonNode& node) {
  const std::uint64_t n = node.positive_integer();
  if (n > 10'000'000) node.fail("expected at most 10000000 impacts a step, got " + node.describe());
  return n;
}

std::string layer_name(const JsonNode& node) {
  std::string name = node.string();
  if (name.empty()) node.fail("expected the children's layer name, got an empty string");
  return name;
}

}  // namespace

std::optional<OnCollision> on_collision(const JsonNode& node) {
  if (node.value().is_null()) return std::nullopt;
  const JsonObject o = node.object({"spawn", "count", "speed", "spread", "min_speed", "kill", "stick", "lifetime",
                                    "size", "colour", "alpha", "alpha_over_life", "drag", "budget", "max_particles"});
  OnCollision c;
  c.spawn = o.get("spawn", c.spawn, layer_name);
  c.count = o.get("count", c.count, children_per_impact);
  c.speed = o.get("speed", c.speed, non_negative_range);
  c.spread = o.get("spread", c.spread, surface_spread);
  c.min_speed = o.get("min_speed", c.min_speed, &JsonNode::non_negative_real);
  c.kill = o.get("kill", c.kill, boolean);
  c.stick = o.get("stick", c.stick, boolean);
  if (c.kill && c.stick) o.at("stick").fail("a particle that is killed on impact cannot also stick: give kill or stick");
  c.lifetime = o.get("lifetime", c.lifetime, positive_range);
  c.size = o.get("size", c.size, non_negative_range);
  c.colour = o.get("colour", c.colour, colour_range);
  c.alpha = o.get("alpha", c.alpha, &JsonNode::unit_interval_real);
  c.alpha_over_life = o.get("alpha_over_life", c.alpha_over_life, unit_life_curve);
  c.drag = o.get("drag", c.drag, &JsonNode::non_negative_real);
  c.budget = o.get("budget", c.budget, impact_budget);
  c.max_particles = o.get("max_particles", c.max_particles, particle_budget);
  return c;
}

nlohmann::ordered_json to_json_value(const std::optional<OnCollision>& value) {
  if (!value) return nullptr;
  const OnCollision& c = *value;
  return {{"spawn", c.spawn},
          {"count", to_json_value(c.count)},
          {"speed", to_json_value(c.speed)},
          {"spread", to_json_value(c.spread)},
          {"min_speed", to_json_value(c.min_speed)},
          {"kill", c.kill},
          {"stick", c.stick},
          {"lifetime", to_json_value(c.lifetime)},
          {"size", to_json_value(c.size)},
          {"colour", to_json_value(c.colour)},
          {"alpha", to_json_value(c.alpha)},
          {"alpha_over_life", to_json_value(c.alpha_over_life)},
          {"drag", to_json_value(c.drag)},
          {"budget", to_json_value(c.budget)},
          {"max_particles", to_json_value(c.max_particles)}};
}

void add_on_collision(std::vector<LayerBlueprint>& layers, std::size_t parent, const OnCollision& c,
                      const Vec3f& gravity, const BlueprintContext& context) {
  layers[parent].reaction = ContactReaction{c.min_speed, c.kill, c.stick};
  layers[parent].contact_budget = static_cast<std::size_t>(c.budget);
  if (c.count == 0) return;

  ImpactBurst burst;
  burst.count = c.count;
  burst.speed = c.speed;
  burst.spread = c.spread;
  burst.min_speed = c.min_speed;
  burst.attributes = SpawnAttributes{c.lifetime, c.colour.from, c.colour.to, c.alpha, c.size, 1.0f};

  LayerBlueprint children;
  children.name = c.spawn;
  const std::uint64_t room =
      layers[parent].emitter ? peak_impact_children(*layers[parent].emitter, burst, context.dt) : c.max_particles;
  children.pool = {static_cast<std::size_t>(std::min(room, c.max_particles)),
                   ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size};
  std::vector<ForceField> own;
  if (gravity != Vec3f::Zero()) own.push_back(Gravity{gravity});
  if (c.drag > 0.0f) own.push_back(Drag{c.drag});
  children.model.forces = preset_forces(context.shared_forces, own);
  children.model.planes.assign(context.shared_planes.begin(), context.shared_planes.end());
  children.model.colliders = ColliderSet({context.shared_colliders.begin(), context.shared_colliders.end()});
  children.model.look.alpha = c.alpha_over_life;

  layers[parent].impact_burst = burst;
  layers[parent].impact_target = layers.size();
  layers.push_back(std::move(children));
}

}  // namespace plume
