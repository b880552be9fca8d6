#include "effects/presets/emitter_effect.hpp"

#include <algorithm>
#include <array>

#include "effects/presets/shared_forces.hpp"
#include "emitters/pool_capacity.hpp"

namespace plume {
namespace {

using P = EmitterEffectParameters;

// Steps between checks of the particles at rest: at most a second's worth at 1 kHz.
std::uint32_t rest_check_steps(const JsonNode& node) {
  const std::uint64_t n = node.unsigned_integer();
  if (n > 1000) node.fail("expected 0 (no resting) to 1000 steps between checks, got " + node.describe());
  return static_cast<std::uint32_t>(n);
}

constexpr std::array kParameters = {
    parameter<&P::rate, &JsonNode::non_negative_number>("rate", "particles per second, spawned continuously"),
    parameter<&P::bursts, bursts>("bursts", "extra particles at once: [{\"time\": s after start, \"count\": n}]"),
    parameter<&P::lifetime, positive_range>("lifetime", "seconds a particle lives, uniform in [lo, hi]"),
    parameter<&P::shape, spawn_shape>("shape", "where particles appear around the position: point, sphere, box, disc, cone"),
    parameter<&P::direction, &JsonNode::direction>("direction", "axis of the cone particles are fired along"),
    parameter<&P::spread, spread_degrees>("spread", "half-angle of that cone, degrees"),
    parameter<&P::speed, non_negative_range>("speed", "launch speed, m/s, uniform in [lo, hi]"),
    parameter<&P::inherit, &JsonNode::real>("inherit", "share of the emitter's velocity particles keep"),
    parameter<&P::mass, particle_mass>("mass", "kg per particle"),
    parameter<&P::colour, colour_range>("colour", "colour at birth, [r, g, b] or [from, to]"),
    parameter<&P::alpha, &JsonNode::unit_interval_real>("alpha", "opacity at birth"),
    parameter<&P::size, non_negative_range>("size", "diameter at birth, m, uniform in [lo, hi]"),
    parameter<&P::colour_over_life, colour_ramp>("colour_over_life", "colour ramp [[age, r, g, b], ...], age in [0, 1]; [] keeps the birth colour"),
    parameter<&P::alpha_over_life, unit_life_curve>("alpha_over_life", "opacity curve [[age, a], ...]; [] keeps the birth alpha"),
    parameter<&P::size_over_life, non_negative_life_curve>("size_over_life", "diameter curve [[age, m], ...]; [] keeps the birth size"),
    parameter<&P::flicker, &JsonNode::unit_interval_real>("flicker", "how deep opacity flickers, 0 none to 1 fully out"),
    parameter<&P::flicker_rate, &JsonNode::non_negative_real>("flicker_rate", "flickers per second of age"),
    parameter<&P::gravity, &JsonNode::vec3>("gravity", "acceleration g, m/s^2: f = m g; a gravity in the scene's forces replaces it"),
    parameter<&P::drag, &JsonNode::non_negative_real>("drag", "k, N s/m: f = k (w - v), drag towards the air"),
    parameter<&P::wind, &JsonNode::vec3>("wind", "the air's velocity w, m/s"),
    parameter<&P::gust_amplitude, &JsonNode::non_negative_real>("gust_amplitude", "gusts: w (1 + A sin 2 pi f t), A"),
    parameter<&P::gust_frequency, &JsonNode::non_negative_real>("gust_frequency", "gusts per second, f"),
    parameter<&P::lift, &JsonNode::real>("lift", "buoyancy b, m/s^2 upwards while hot: f = m b / (1 + age / cooling_time)"),
    parameter<&P::cooling_time, &JsonNode::positive_real>("cooling_time", "seconds for the lift to halve"),
    parameter<&P::turbulence, &JsonNode::non_negative_real>("turbulence", "curl-noise eddy speed, m/s (carried by drag)"),
    parameter<&P::turbulence_scale, &JsonNode::positive_real>("turbulence_scale", "eddy size, m"),
    parameter<&P::turbulence_every, field_every>(
        "turbulence_every", "steps between evaluations of the turbulence, each a kick of that many steps' force"),
    parameter<&P::ground, optional_height>("ground", "height of a ground plane y = h, or null for none"),
    parameter<&P::ground_restitution, &JsonNode::unit_interval_real>("ground_restitution", "bounce off the ground, 0 to 1"),
    parameter<&P::ground_friction, &JsonNode::non_negative_real>("ground_friction", "Coulomb friction on the ground"),
    parameter<&P::on_collision, on_collision>(
        "on_collision", "on an impact on a collider or plane: {\"kill\", \"stick\", \"count\" children into layer \"spawn\", ...} (README: Collision events)"),
    parameter<&P::max_particles, particle_budget>("max_particles", "pool cap; spawns beyond it are dropped and counted"),
    parameter<&P::rest_check, rest_check_steps>(
        "rest_check", "steps between checks of particles lying still on the ground, which rest between them; 0: none rest"),
    parameter<&P::blend, blend_mode>("blend", "how the renderer blends: additive or alpha"),
    parameter<&P::stretch, &JsonNode::non_negative_real>("stretch", "sprites drawn as streaks along the velocity over the path of this many s; 0 round"),
    parameter<&P::sprite, sprite_shape>("sprite", "sprite texture: round, puff (noisy smoke) or flame (a flickering flipbook)"),
    parameter<&P::lit, &JsonNode::boolean>("lit", "alpha sprites shaded by the scene's light, with self-shadowing (final quality)"),
    parameter<&P::trail, trail_look>("trail", "a ribbon behind each particle: {\"length\": points, \"width\": m, \"fade\": exponent}"),
};

}  // namespace

std::span<const PresetParameter<EmitterEffectParameters>> emitter_effect_parameters() { return kParameters; }

LayerBlueprint emitter_effect_layer(std::string_view preset, const EmitterEffectParameters& p,
                                    const BlueprintContext& context) {
  Emitter emitter;
  emitter.shape = p.shape;
  emitter.rate = p.rate;
  emitter.bursts = p.bursts;
  emitter.velocity = VelocityCone{p.direction, p.spread, p.speed, p.inherit};
  emitter.attributes = SpawnAttributes{p.lifetime, p.colour.from, p.colour.to, p.alpha, p.size, p.mass};

  std::vector<ForceField> own;
  if (p.gravity != Vec3f::Zero()) own.push_back(Gravity{p.gravity});
  if (p.drag > 0.0f) own.push_back(Wind{p.wind, p.drag, p.gust_amplitude, p.gust_frequency});
  if (p.lift != 0.0f) own.push_back(Buoyancy{{0.0f, 1.0f, 0.0f}, p.lift, p.cooling_time});
  if (p.turbulence > 0.0f && p.drag > 0.0f) {
    own.push_back(CurlNoise{p.drag * p.turbulence / p.mass, p.turbulence_scale, p.wind, context.noise_seed,
                            p.turbulence_every});
  }
  ParticleModel model;
  model.forces = preset_forces(context.shared_forces, own);
  model.planes.assign(context.shared_planes.begin(), context.shared_planes.end());
  if (p.ground) {
    Plane ground;
    ground.point = Vec3f(0.0f, *p.ground, 0.0f);
    ground.restitution = p.ground_restitution;
    ground.friction = p.ground_friction;
    model.planes.push_back(ground);
  }
  model.colliders = ColliderSet({context.shared_colliders.begin(), context.shared_colliders.end()});
  model.rest_check_every = p.rest_check;
  model.look.colour = p.colour_over_life;
  model.look.alpha = p.alpha_over_life;
  // Flicker scales an alpha curve; without one, the birth alpha is the curve.
  if (p.flicker > 0.0f && model.look.alpha.empty()) model.look.alpha.add_key(0.0f, {p.alpha});
  model.look.size = p.size_over_life;
  model.look.flicker = Flicker{p.flicker, p.flicker_rate};

  LayerBlueprint layer;
  layer.name = std::string(preset);
  layer.pool = PoolDescription{static_cast<std::size_t>(std::min(peak_live(emitter, context.dt), p.max_particles)),
                               ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size};
  layer.model = std::move(model);
  layer.emitter = std::move(emitter);
  layer.stretch = p.stretch;
  layer.sprite = p.sprite;
  layer.lit = p.lit;
  layer.trail = p.trail;
  return layer;
}

}  // namespace plume
