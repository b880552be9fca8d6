#include "effects/presets/fluid_effect.hpp"

#include <cmath>
#include <cstdio>

#include "effects/scene/physics_parsers.hpp"
#include "effects/world/particle_budget.hpp"
#include "systems/fluid/sph_fluid.hpp"

namespace plume {
namespace {

void parse_block(const JsonNode& node, FluidParameters& p) {
  const JsonObject o = node.object({"min", "max"});
  p.block_min = o.at("min").vec3();
  p.block_max = o.at("max").vec3();
  for (int a = 0; a < 3; ++a) {
    if (!(p.block_min[a] < p.block_max[a])) {
      char text[160];
      std::snprintf(text, sizeof text, "min must be below max on every axis, but %c runs from %g to %g", "xyz"[a],
                    static_cast<double>(p.block_min[a]), static_cast<double>(p.block_max[a]));
      node.fail(text);
    }
  }
}

}  // namespace

FluidEffect parse_fluid_effect(const JsonObject& o) {
  o.allow_only({"type", "name", "block", "spacing", "rest_density", "viscosity", "artificial_viscosity", "sound_speed",
                "gravity", "planes"});
  FluidEffect effect;
  FluidParameters& p = effect.parameters;
  parse_block(o.at("block"), p);
  const JsonNode spacing = o.at("spacing");
  p.spacing = spacing.positive_real();
  // The count in double: a tiny spacing overflows any integer.
  double count = 1.0;
  for (int a = 0; a < 3; ++a) count *= std::floor((static_cast<double>(p.block_max[a]) - p.block_min[a]) / p.spacing + 1e-3);
  if (count < 1.0) spacing.fail("the block is thinner than one spacing on some axis");
  if (count > kMaxFluidParticles) {
    char text[160];
    std::snprintf(text, sizeof text, "fills the block with %.3g particles, more than the %.0f a fluid may hold", count,
                  kMaxFluidParticles);
    spacing.fail(text);
  }
  if (const auto problem = particle_count_problem(static_cast<std::uint64_t>(count), {}, physical_memory_bytes())) {
    spacing.fail(*problem);
  }
  p.rest_density = o.get("rest_density", p.rest_density, &JsonNode::positive_real);
  p.viscosity = o.get("viscosity", p.viscosity, &JsonNode::non_negative_real);
  p.artificial_viscosity = o.get("artificial_viscosity", p.artificial_viscosity, &JsonNode::non_negative_real);
  p.sound_speed = o.get("sound_speed", p.sound_speed, &JsonNode::non_negative_real);
  p.gravity = o.get("gravity", p.gravity, &JsonNode::vec3);
  if (const auto planes = o.find("planes")) effect.planes = parse_planes(*planes);
  return effect;
}

ParticleSystem build_fluid_system(const FluidEffect& effect, std::span<const ForceField> shared_forces,
                                  std::span<const Plane> shared_planes) {
  ParticleModel model;
  model.fluid = effect.parameters;
  // The scene's gravity, where it gives one, replaces the fluid's own (as for the presets).
  bool scene_gravity = false;
  for (const ForceField& f : shared_forces) {
    if (const auto* g = std::get_if<Gravity>(&f)) {
      model.fluid->gravity = scene_gravity ? Vec3f(model.fluid->gravity + g->g) : g->g;
      scene_gravity = true;
    }
  }
  model.planes.assign(shared_planes.begin(), shared_planes.end());
  model.planes.insert(model.planes.end(), effect.planes.begin(), effect.planes.end());
  ParticleSystem system(PoolDescription{fluid_particle_count(effect.parameters), {}}, std::move(model));
  system.fluid()->fill(system.pool());
  return system;
}

}  // namespace plume
