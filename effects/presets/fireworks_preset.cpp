#include "effects/presets/fireworks_preset.hpp"

#include <algorithm>
#include <array>

#include "effects/presets/shared_forces.hpp"
#include "emitters/pool_capacity.hpp"

namespace plume {
namespace {

using P = FireworksParameters;

std::uint32_t sparks_per_rocket(const JsonNode& node) {
  const std::uint64_t n = node.positive_integer();
  if (n > 1'000'000) node.fail("expected at most 1000000 sparks per rocket, got " + node.describe());
  return static_cast<std::uint32_t>(n);
}

// {"radius": r, "stiffness": k}, as a separation force takes them; null (or absent) for none.
std::optional<Separation> spark_separation(const JsonNode& node) {
  if (node.value().is_null()) return std::nullopt;
  const JsonObject o = node.object({"radius", "stiffness"});
  Separation f;
  f.radius = o.get("radius", f.radius, &JsonNode::positive_real);
  f.stiffness = o.get("stiffness", f.stiffness, &JsonNode::non_negative_real);
  return f;
}

// An "on_collision" for the sparks whose children's layer is not named like the fireworks' own:
// the renderer's trails and the CSV dump ("show/sparks") tell an effect's layers apart by name.
std::optional<OnCollision> spark_on_collision(const JsonNode& node) {
  std::optional<OnCollision> reaction = on_collision(node);
  if (reaction && (reaction->spawn == "rockets" || reaction->spawn == "sparks")) {
    node.object().at("spawn").fail(
        "expected a layer name other than the fireworks' own \"rockets\" and \"sparks\", got \"" + reaction->spawn + "\"");
  }
  return reaction;
}

}  // namespace

nlohmann::ordered_json to_json_value(const std::optional<Separation>& f) {
  if (!f) return nullptr;
  return {{"radius", to_json_value(f->radius)}, {"stiffness", to_json_value(f->stiffness)}};
}

namespace {

constexpr std::array kParameters = {
    parameter<&P::rate, &JsonNode::non_negative_number>("rate", "rockets per second"),
    parameter<&P::bursts, bursts>("bursts", "extra rockets at once: [{\"time\": s after start, \"count\": n}]"),
    parameter<&P::lifetime, positive_range>("lifetime", "a rocket's fuse, s: it bursts when it runs out"),
    parameter<&P::shape, spawn_shape>("shape", "the launch pad around the position: point, sphere, box, disc, cone"),
    parameter<&P::direction, &JsonNode::direction>("direction", "axis rockets are launched along"),
    parameter<&P::spread, spread_degrees>("spread", "half-angle of the launch cone, degrees"),
    parameter<&P::speed, non_negative_range>("speed", "launch speed, m/s"),
    parameter<&P::inherit, &JsonNode::real>("inherit", "share of the emitter's velocity rockets keep"),
    parameter<&P::rocket_colour, colour>("rocket_colour", "a rocket's colour"),
    parameter<&P::rocket_size, &JsonNode::non_negative_real>("rocket_size", "a rocket's diameter, m"),
    parameter<&P::rocket_drag, &JsonNode::non_negative_real>("rocket_drag", "k of a rocket's drag f = -k v"),
    parameter<&P::sparks, sparks_per_rocket>("sparks", "sparks each rocket bursts into"),
    parameter<&P::spark_speed, non_negative_range>("spark_speed", "speed sparks fly out of the shell at, m/s"),
    parameter<&P::spark_inherit, &JsonNode::real>("spark_inherit", "share of the rocket's velocity sparks keep"),
    parameter<&P::spark_lifetime, positive_range>("spark_lifetime", "seconds a spark lives"),
    parameter<&P::spark_size, non_negative_range>("spark_size", "a spark's diameter, m"),
    parameter<&P::spark_stretch, &JsonNode::non_negative_real>("spark_stretch", "sparks drawn as streaks over the path of this many s; 0 round"),
    parameter<&P::rocket_trail, trail_look>("rocket_trail", "a ribbon behind each rocket: {\"length\": points, \"width\": m, \"fade\": exponent}"),
    parameter<&P::spark_trail, trail_look>("spark_trail", "a ribbon behind each spark: {\"length\": points, \"width\": m, \"fade\": exponent}"),
    parameter<&P::spark_drag, &JsonNode::non_negative_real>("spark_drag", "k of a spark's drag f = -k v"),
    parameter<&P::spark_colours, palette>("spark_colours", "palette a shell's colour is picked from, [[r, g, b], ...]"),
    parameter<&P::spark_alpha_over_life, unit_life_curve>("spark_alpha_over_life", "a spark's opacity curve [[age, a], ...]"),
    parameter<&P::spark_separation, spark_separation>(
        "spark_separation", "{\"radius\": m, \"stiffness\": N}: sparks push apart closer than the radius; null for none"),
    parameter<&P::spark_on_collision, spark_on_collision>(
        "spark_on_collision", "on a spark's impact on a collider or plane: as on_collision, {\"kill\", \"stick\", "
                              "\"count\" children into layer \"spawn\", ...}; null for none"),
    parameter<&P::gravity, &JsonNode::vec3>(
        "gravity", "acceleration g, m/s^2, on rockets and sparks; a gravity in the scene's forces replaces it"),
    parameter<&P::max_particles, particle_budget>("max_particles", "cap of each pool; spawns beyond it are dropped and counted"),
    parameter<&P::blend, blend_mode>("blend", "how the renderer blends: additive or alpha"),
};

ParticleModel falling(const FireworksParameters& p, float drag, const BlueprintContext& context) {
  std::vector<ForceField> own;
  if (p.gravity != Vec3f::Zero()) own.push_back(Gravity{p.gravity});
  if (drag > 0.0f) own.push_back(Drag{drag});
  ParticleModel model;
  model.forces = preset_forces(context.shared_forces, own);
  model.planes.assign(context.shared_planes.begin(), context.shared_planes.end());
  model.colliders = ColliderSet({context.shared_colliders.begin(), context.shared_colliders.end()});
  return model;
}

}  // namespace

std::span<const PresetParameter<FireworksParameters>> fireworks_parameters() { return kParameters; }

std::vector<LayerBlueprint> fireworks_layers(const FireworksParameters& p, const BlueprintContext& context) {
  constexpr ColumnGroup kColumns = ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size;
  Emitter rockets;
  rockets.shape = p.shape;
  rockets.rate = p.rate;
  rockets.bursts = p.bursts;
  rockets.velocity = VelocityCone{p.direction, p.spread, p.speed, p.inherit};
  rockets.attributes = SpawnAttributes{p.lifetime, p.rocket_colour, p.rocket_colour, 1.0f,
                                       FloatRange{p.rocket_size, p.rocket_size}, 1.0f};

  DeathBurst shell;
  shell.count = p.sparks;
  shell.speed = p.spark_speed;
  shell.inherit = p.spark_inherit;
  shell.palette = p.spark_colours;
  shell.attributes.lifetime = p.spark_lifetime;
  shell.attributes.size = p.spark_size;

  LayerBlueprint rocket_layer;
  rocket_layer.name = "rockets";
  rocket_layer.pool = {static_cast<std::size_t>(std::min(peak_live(rockets, context.dt), p.max_particles)), kColumns};
  rocket_layer.model = falling(p, p.rocket_drag, context);

  LayerBlueprint spark_layer;
  spark_layer.name = "sparks";
  spark_layer.pool = {static_cast<std::size_t>(std::min(peak_children(rockets, shell, context.dt), p.max_particles)),
                      kColumns};
  spark_layer.model = falling(p, p.spark_drag, context);
  spark_layer.model.look.alpha = p.spark_alpha_over_life;
  if (p.spark_separation) spark_layer.model.interactions.push_back(*p.spark_separation);
  spark_layer.stretch = p.spark_stretch;
  spark_layer.trail = p.spark_trail;
  rocket_layer.trail = p.rocket_trail;

  rocket_layer.emitter = std::move(rockets);
  rocket_layer.death_burst = std::move(shell);
  rocket_layer.burst_target = 1;
  std::vector<LayerBlueprint> layers;
  layers.push_back(std::move(rocket_layer));
  layers.push_back(std::move(spark_layer));
  // After both, so the children's layer comes third and the rockets' burst_target stays 1.
  if (p.spark_on_collision) add_on_collision(layers, 1, *p.spark_on_collision, p.gravity, context);
  return layers;
}

}  // namespace plume
