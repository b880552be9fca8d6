#include "effects/presets/particles_effect.hpp"

#include <array>
#include <string>

#include "effects/scene/collider_parsers.hpp"
#include "effects/scene/named_choice.hpp"
#include "effects/scene/physics_parsers.hpp"
#include "effects/world/particle_budget.hpp"
#include "emitters/rain_block.hpp"

namespace plume {
namespace {

constexpr std::array<NamedChoice<ParticleLayout>, 1> kLayouts = {{{"w1", ParticleLayout::w1}}};

// Masses far from 1 make 1/m or m g leave float range.
constexpr double kSmallestMass = 1e-30;
constexpr double kLargestMass = 1e30;

float inverse_mass(const JsonNode& node) {
  const double mass = node.number();
  if (mass == 0.0) return 0.0f;
  if (!(mass >= kSmallestMass && mass <= kLargestMass)) {
    node.fail("expected 0 (pinned) or a positive mass from 1e-30 to 1e30, got " + node.describe());
  }
  return static_cast<float>(1.0 / mass);
}

InitialParticle parse_particle(const JsonNode& node) {
  const JsonObject o = node.object({"x", "v", "mass"});
  InitialParticle p;
  p.position = o.get("x", p.position, &JsonNode::vec3);
  p.velocity = o.get("v", p.velocity, &JsonNode::vec3);
  p.inverse_mass = o.get("mass", p.inverse_mass, inverse_mass);
  return p;
}

std::vector<InitialParticle> parse_particle_list(const JsonNode& node) {
  std::vector<InitialParticle> particles;
  for (const JsonNode& item : node.elements()) particles.push_back(parse_particle(item));
  if (particles.empty()) node.fail("expected at least one particle");
  return particles;
}

GeneratedParticles parse_generated(const JsonNode& node) {
  const JsonObject o = node.object({"layout", "count"});
  GeneratedParticles g;
  if (const auto layout = o.find("layout")) g.layout = choose(*layout, "layout", kLayouts);
  if (const auto count = o.find("count")) {
    const std::uint64_t n = count->positive_integer();
    if (const auto problem = particle_count_problem(n, ColumnGroup{}, physical_memory_bytes())) {
      count->fail(*problem);
    }
    g.count = static_cast<std::size_t>(n);
  }
  return g;
}

std::uint32_t particle_index(const JsonNode& node, std::size_t particles) {
  const std::uint64_t i = node.unsigned_integer();
  if (i >= particles) {
    node.fail("particle index " + std::to_string(i) + " is out of range: the effect has " +
              std::to_string(particles) + " particles");
  }
  return static_cast<std::uint32_t>(i);
}

DampedSpring parse_spring(const JsonNode& node, std::span<const InitialParticle> particles) {
  const JsonObject o = node.object({"a", "b", "rest", "ks", "kd"});
  DampedSpring s;
  s.a = particle_index(o.at("a"), particles.size());
  const JsonNode b = o.at("b");
  s.b = particle_index(b, particles.size());
  if (s.a == s.b) b.fail("a spring joins two different particles, but both ends are " + std::to_string(s.b));
  s.rest_length = (particles[s.a].position - particles[s.b].position).norm();
  s.rest_length = o.get("rest", s.rest_length, &JsonNode::non_negative_real);
  s.stiffness = o.get("ks", s.stiffness, &JsonNode::non_negative_real);
  s.damping = o.get("kd", s.damping, &JsonNode::non_negative_real);
  return s;
}

}  // namespace

std::size_t particle_count(const ParticlesEffect& effect) {
  if (const auto* given = std::get_if<std::vector<InitialParticle>>(&effect.particles)) return given->size();
  return std::get<GeneratedParticles>(effect.particles).count;
}

ParticlesEffect parse_particles_effect(const JsonObject& o) {
  o.allow_only({"type", "name", "particles", "generate", "springs", "forces", "planes", "colliders"});
  ParticlesEffect effect;
  const std::optional<JsonNode> given = o.find("particles");
  const std::optional<JsonNode> generated = o.find("generate");
  if (given && generated) o.node().fail("takes \"particles\" or \"generate\", not both");
  if (given) {
    effect.particles = parse_particle_list(*given);
  } else if (generated) {
    effect.particles = parse_generated(*generated);
  } else {
    o.node().fail("needs \"particles\" (a list) or \"generate\" (a layout)");
  }
  if (const auto springs = o.find("springs")) {
    const auto* particles = std::get_if<std::vector<InitialParticle>>(&effect.particles);
    if (particles == nullptr) springs->fail("springs join given \"particles\", not a generated layout");
    for (const JsonNode& item : springs->elements()) effect.springs.push_back(parse_spring(item, *particles));
  }
  if (const auto forces = o.find("forces")) {
    EffectForces own = parse_effect_forces(*forces);
    effect.forces = std::move(own.fields);
    effect.interactions = std::move(own.interactions);
  }
  if (const auto planes = o.find("planes")) effect.planes = parse_planes(*planes);
  if (const auto colliders = o.find("colliders")) effect.colliders = parse_colliders(*colliders);
  return effect;
}

ParticleSystem build_system(const ParticlesEffect& effect, std::span<const ForceField> shared_forces,
                            std::span<const Plane> shared_planes, std::span<const Collider> shared_colliders) {
  const std::size_t n = particle_count(effect);
  ParticleModel model;
  model.forces.assign(shared_forces.begin(), shared_forces.end());
  model.forces.insert(model.forces.end(), effect.forces.begin(), effect.forces.end());
  model.interactions = effect.interactions;
  model.planes.assign(shared_planes.begin(), shared_planes.end());
  model.planes.insert(model.planes.end(), effect.planes.begin(), effect.planes.end());
  for (const Collider& c : shared_colliders) model.colliders.add(c);
  for (const Collider& c : effect.colliders) model.colliders.add(c);
  model.springs = SpringSet(effect.springs, n);
  ParticleSystem system(PoolDescription{n, ColumnGroup{}}, std::move(model));

  ParticlePool& pool = system.pool();
  if (const auto* given = std::get_if<std::vector<InitialParticle>>(&effect.particles)) {
    const SpawnRange range = pool.spawn(given->size());
    for (std::size_t i = 0; i < range.count; ++i) {
      const InitialParticle& p = (*given)[i];
      const std::size_t slot = range.first + i;
      pool.column(Attribute::px)[slot] = p.position.x();
      pool.column(Attribute::py)[slot] = p.position.y();
      pool.column(Attribute::pz)[slot] = p.position.z();
      pool.column(Attribute::vx)[slot] = p.velocity.x();
      pool.column(Attribute::vy)[slot] = p.velocity.y();
      pool.column(Attribute::vz)[slot] = p.velocity.z();
      pool.column(Attribute::inverse_mass)[slot] = p.inverse_mass;
    }
  } else {
    switch (std::get<GeneratedParticles>(effect.particles).layout) {
      case ParticleLayout::w1: spawn_rain_block(pool, n); break;
    }
  }
  return system;
}

}  // namespace plume
