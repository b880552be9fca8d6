#include "effects/scene/physics_parsers.hpp"

#include <array>

#include "effects/scene/named_choice.hpp"
#include "effects/scene/parameter_values.hpp"

namespace plume {
namespace {

ForceField parse_gravity(const JsonObject& o) {
  o.allow_only({"type", "g"});
  Gravity f;
  f.g = o.get("g", f.g, &JsonNode::vec3);
  return f;
}

ForceField parse_drag(const JsonObject& o) {
  o.allow_only({"type", "k"});
  Drag f;
  // Negative drag would pump energy in: not drag.
  f.k = o.get("k", f.k, &JsonNode::non_negative_real);
  return f;
}

ForceField parse_wind(const JsonObject& o) {
  o.allow_only({"type", "velocity", "coefficient", "gust_amplitude", "gust_frequency"});
  Wind f;
  f.velocity = o.get("velocity", f.velocity, &JsonNode::vec3);
  f.coefficient = o.get("coefficient", f.coefficient, &JsonNode::non_negative_real);
  f.gust_amplitude = o.get("gust_amplitude", f.gust_amplitude, &JsonNode::non_negative_real);
  f.gust_frequency = o.get("gust_frequency", f.gust_frequency, &JsonNode::non_negative_real);
  return f;
}

ForceField parse_vortex(const JsonObject& o) {
  o.allow_only({"type", "centre", "axis", "strength", "core_radius"});
  Vortex f;
  f.centre = o.get("centre", f.centre, &JsonNode::vec3);
  f.axis = o.get("axis", f.axis, &JsonNode::direction);
  f.strength = o.get("strength", f.strength, &JsonNode::real);
  // A zero core radius divides by zero on the axis.
  f.core_radius = o.get("core_radius", f.core_radius, &JsonNode::positive_real);
  return f;
}

ForceField parse_attractor(const JsonObject& o) {
  o.allow_only({"type", "centre", "strength", "softening"});
  Attractor f;
  f.centre = o.get("centre", f.centre, &JsonNode::vec3);
  f.strength = o.get("strength", f.strength, &JsonNode::real);
  // Zero softening divides by zero at the centre.
  f.softening = o.get("softening", f.softening, &JsonNode::positive_real);
  return f;
}

ForceField parse_buoyancy(const JsonObject& o) {
  o.allow_only({"type", "up", "lift", "cooling_time"});
  Buoyancy f;
  f.up = o.get("up", f.up, &JsonNode::direction);
  f.lift = o.get("lift", f.lift, &JsonNode::real);
  // The lift falls off as 1 / (1 + age / t_c): t_c = 0 would divide by zero.
  f.cooling_time = o.get("cooling_time", f.cooling_time, &JsonNode::positive_real);
  return f;
}

std::uint32_t noise_seed(const JsonNode& node) {
  const std::uint64_t seed = node.unsigned_integer();
  if (seed > 0xffffffffu) node.fail("expected a seed from 0 to 4294967295, got " + node.describe());
  return static_cast<std::uint32_t>(seed);
}

ForceField parse_curl_noise(const JsonObject& o) {
  o.allow_only({"type", "amplitude", "scale", "drift", "seed", "every"});
  CurlNoise f;
  f.amplitude = o.get("amplitude", f.amplitude, &JsonNode::non_negative_real);
  // The noise is sampled at x / scale.
  f.scale = o.get("scale", f.scale, &JsonNode::positive_real);
  f.drift = o.get("drift", f.drift, &JsonNode::vec3);
  f.seed = o.get("seed", f.seed, noise_seed);
  f.every = o.get("every", f.every, field_every);
  return f;
}

using ForceParser = ForceField (*)(const JsonObject&);

constexpr std::array<NamedChoice<ForceParser>, 7> kForceTypes = {{
    {"gravity", parse_gravity},
    {"drag", parse_drag},
    {"wind", parse_wind},
    {"vortex", parse_vortex},
    {"attractor", parse_attractor},
    {"buoyancy", parse_buoyancy},
    {"curl_noise", parse_curl_noise},
}};

// A radius 0 would make neighbours of nobody and divide by zero.
InteractionForce parse_separation(const JsonObject& o) {
  o.allow_only({"type", "radius", "stiffness"});
  Separation f;
  f.radius = o.get("radius", f.radius, &JsonNode::positive_real);
  f.stiffness = o.get("stiffness", f.stiffness, &JsonNode::non_negative_real);
  return f;
}

InteractionForce parse_flocking(const JsonObject& o) {
  o.allow_only({"type", "radius", "separation", "alignment", "cohesion", "max_speed"});
  Flocking f;
  f.radius = o.get("radius", f.radius, &JsonNode::positive_real);
  f.separation = o.get("separation", f.separation, &JsonNode::non_negative_real);
  f.alignment = o.get("alignment", f.alignment, &JsonNode::non_negative_real);
  f.cohesion = o.get("cohesion", f.cohesion, &JsonNode::non_negative_real);
  f.max_speed = o.get("max_speed", f.max_speed, &JsonNode::positive_real);
  return f;
}

using InteractionParser = InteractionForce (*)(const JsonObject&);

constexpr std::array<NamedChoice<InteractionParser>, 2> kInteractionTypes = {{
    {"separation", parse_separation},
    {"flocking", parse_flocking},
}};

// The interaction parser for an item's type, or null when it names a field.
InteractionParser interaction_parser(const JsonObject& o) {
  const JsonNode type = o.at("type");
  if (!type.value().is_string()) return nullptr;
  const InteractionParser* parser = find_choice(type.value().get<std::string>(), kInteractionTypes);
  return parser != nullptr ? *parser : nullptr;
}

ForceField parse_force(const JsonNode& node) {
  const JsonObject o = node.object();
  const ForceParser parse = choose(o.at("type"), "force type", kForceTypes);
  return parse(o);
}

Plane parse_plane(const JsonNode& node) {
  const JsonObject o = node.object({"point", "normal", "restitution", "friction", "epsilon"});
  Plane p;
  p.point = o.get("point", p.point, &JsonNode::vec3);
  p.normal = o.get("normal", p.normal, &JsonNode::direction);
  p.restitution = o.get("restitution", p.restitution, &JsonNode::unit_interval_real);
  p.friction = o.get("friction", p.friction, &JsonNode::non_negative_real);
  p.epsilon = o.get("epsilon", p.epsilon, &JsonNode::non_negative_real);
  return p;
}

}  // namespace

std::vector<ForceField> parse_forces(const JsonNode& array) {
  std::vector<ForceField> forces;
  for (const JsonNode& item : array.elements()) {
    if (interaction_parser(item.object())) {
      item.fail("a force between particles acts within one effect: list it in that effect's \"forces\"");
    }
    forces.push_back(parse_force(item));
  }
  return forces;
}

EffectForces parse_effect_forces(const JsonNode& array) {
  EffectForces forces;
  for (const JsonNode& item : array.elements()) {
    const JsonObject o = item.object();
    if (const InteractionParser parse = interaction_parser(o)) {
      forces.interactions.push_back(parse(o));
    } else {
      forces.fields.push_back(parse_force(item));
    }
  }
  return forces;
}

std::vector<Plane> parse_planes(const JsonNode& array) {
  std::vector<Plane> planes;
  for (const JsonNode& item : array.elements()) planes.push_back(parse_plane(item));
  return planes;
}

}  // namespace plume
