#include "effects/presets/jello_effect.hpp"

#include <array>

#include "effects/presets/spring_effect_model.hpp"

namespace plume {
namespace {

using P = JelloParameters;

// At most 128 particles an edge: 2M particles and about 40M springs.
constexpr std::uint64_t kLargestEdge = 128;

std::uint32_t lattice_edge(const JsonNode& node) {
  const std::uint64_t n = node.positive_integer();
  if (n < 2 || n > kLargestEdge) node.fail("expected from 2 to 128 particles an edge, got " + node.describe());
  return static_cast<std::uint32_t>(n);
}

constexpr std::array kParameters = {
    parameter<&P::size, lattice_edge>("size", "particles along each edge of the cube, 2 to 128"),
    parameter<&P::spacing, &JsonNode::positive_real>("spacing", "rest distance between neighbours, m"),
    parameter<&P::mass, particle_mass>("mass", "kg per particle"),
    parameter<&P::structural, spring_parameters>("structural", "springs between axis neighbours: ks N/m, kd N s/m"),
    parameter<&P::shear, spring_parameters>("shear", "springs on the diagonals of every face and through every cell"),
    parameter<&P::bend, spring_parameters>("bend", "springs two cells apart along each axis"),
    parameter<&P::gravity, &JsonNode::vec3>(
        "gravity", "acceleration g, m/s^2: f = m g; a gravity in the scene's forces replaces it"),
    parameter<&P::drag, &JsonNode::non_negative_real>("drag", "k of air drag f = -k v, N s/m"),
};

constexpr std::array<std::string_view, 4> kLeadingKeys = {"type", "name", "position", "velocity"};

}  // namespace

std::span<const PresetParameter<JelloParameters>> jello_parameters() { return kParameters; }

JelloEffect parse_jello_effect(const JsonObject& o) {
  const std::span<const PresetParameter<P>> table = kParameters;
  const std::vector<std::string_view> keys = parameter_keys(std::span<const std::string_view>(kLeadingKeys), table);
  o.allow_only(std::span<const std::string_view>(keys));
  JelloEffect effect;
  read_parameters(o, table, effect.parameters);
  return effect;
}

ParticleSystem build_jello_system(const JelloEffect& effect, const EffectPlacement& placement,
                                  std::span<const ForceField> shared_forces, std::span<const Plane> shared_planes,
                                  std::span<const Collider> shared_colliders) {
  const P& p = effect.parameters;
  JelloDescription jello;
  jello.size = p.size;
  jello.spacing = p.spacing;
  jello.particle_mass = p.mass;
  jello.origin = placement.position;
  jello.structural = p.structural;
  jello.shear = p.shear;
  jello.bend = p.bend;
  return make_spring_system(make_jello(jello),
                            spring_effect_model(shared_forces, shared_planes, shared_colliders, p.gravity, p.drag),
                            placement.velocity);
}

}  // namespace plume
