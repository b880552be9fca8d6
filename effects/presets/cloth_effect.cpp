#include "effects/presets/cloth_effect.hpp"

#include <array>
#include <cmath>
#include <string>

#include "effects/presets/spring_effect_model.hpp"
#include "effects/scene/named_choice.hpp"

namespace plume {

nlohmann::ordered_json to_json_value(const std::vector<ClothCorner>& corners);

namespace {

using P = ClothParameters;

// Each side at most 2048 particles: a 2048 x 2048 cloth is 4M particles and 25M springs.
constexpr std::uint64_t kLargestSide = 2048;

std::uint32_t grid_side(const JsonNode& node) {
  const std::uint64_t n = node.positive_integer();
  if (n < 2 || n > kLargestSide) node.fail("expected from 2 to 2048 particles, got " + node.describe());
  return static_cast<std::uint32_t>(n);
}

constexpr std::array<NamedChoice<ClothCorner>, 4> kCorners = {{{"top_left", ClothCorner::top_left},
                                                               {"top_right", ClothCorner::top_right},
                                                               {"bottom_left", ClothCorner::bottom_left},
                                                               {"bottom_right", ClothCorner::bottom_right}}};

std::vector<ClothCorner> corners(const JsonNode& node) {
  std::vector<ClothCorner> out;
  for (const JsonNode& item : node.elements()) out.push_back(choose(item, "corner", kCorners));
  return out;
}

constexpr std::array kParameters = {
    parameter<&P::width, grid_side>("width", "particles per row, 2 to 2048"),
    parameter<&P::height, grid_side>("height", "rows, 2 to 2048"),
    parameter<&P::spacing, &JsonNode::positive_real>("spacing", "rest distance between neighbours, m"),
    parameter<&P::mass, particle_mass>("mass", "kg per particle"),
    parameter<&P::across, &JsonNode::direction>("across", "direction of a row, from the position (top-left)"),
    parameter<&P::down, &JsonNode::direction>("down", "direction of a column, perpendicular to across"),
    parameter<&P::stretch, spring_parameters>("stretch", "springs along rows and columns: ks N/m, kd N s/m"),
    parameter<&P::shear, spring_parameters>("shear", "springs on both diagonals of every cell"),
    parameter<&P::bend, spring_parameters>("bend", "springs across two cells, resisting folds"),
    parameter<&P::pinned_corners, corners>("pinned_corners",
                                           "corners held still: top_left, top_right, bottom_left, bottom_right"),
    parameter<&P::pinned, particle_indices>("pinned", "more particles held still, by index row * width + column"),
    parameter<&P::gravity, &JsonNode::vec3>(
        "gravity", "acceleration g, m/s^2: f = m g; a gravity in the scene's forces replaces it"),
    parameter<&P::drag, &JsonNode::non_negative_real>("drag", "k of air drag f = -k v, N s/m"),
};

// The keys an entry takes besides its parameters.
constexpr std::array<std::string_view, 4> kLeadingKeys = {"type", "name", "position", "velocity"};

// |across . down| above this is not a rectangle.
constexpr float kPerpendicular = 1e-3f;

}  // namespace

nlohmann::ordered_json to_json_value(const std::vector<ClothCorner>& corners) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (ClothCorner c : corners) {
    for (const auto& choice : kCorners) {
      if (choice.value == c) a.push_back(std::string(choice.name));
    }
  }
  return a;
}

std::span<const PresetParameter<ClothParameters>> cloth_parameters() { return kParameters; }

ClothEffect parse_cloth_effect(const JsonObject& o) {
  const std::span<const PresetParameter<P>> table = kParameters;
  const std::vector<std::string_view> keys = parameter_keys(std::span<const std::string_view>(kLeadingKeys), table);
  o.allow_only(std::span<const std::string_view>(keys));
  ClothEffect effect;
  P& p = effect.parameters;
  read_parameters(o, table, p);
  if (!(std::abs(p.across.dot(p.down)) <= kPerpendicular)) {
    const JsonNode at = o.find("down") ? *o.find("down") : *o.find("across");
    at.fail("expected \"down\" perpendicular to \"across\" (a rectangular cloth), but across . down = " +
            std::to_string(p.across.dot(p.down)));
  }
  if (const auto pinned = o.find("pinned")) {
    const std::vector<JsonNode> items = pinned->elements();
    const std::uint64_t particles = std::uint64_t{p.width} * p.height;
    for (std::size_t k = 0; k < items.size(); ++k) {
      if (p.pinned[k] >= particles) {
        items[k].fail("particle index " + std::to_string(p.pinned[k]) + " is outside the " + std::to_string(p.width) +
                      " x " + std::to_string(p.height) + " cloth");
      }
    }
  }
  return effect;
}

ParticleSystem build_cloth_system(const ClothEffect& effect, const EffectPlacement& placement,
                                  std::span<const ForceField> shared_forces, std::span<const Plane> shared_planes,
                                  std::span<const Collider> shared_colliders) {
  const P& p = effect.parameters;
  ClothDescription cloth;
  cloth.width = p.width;
  cloth.height = p.height;
  cloth.spacing = p.spacing;
  cloth.particle_mass = p.mass;
  cloth.origin = placement.position;
  cloth.across = p.across;
  cloth.down = p.down;
  cloth.stretch = p.stretch;
  cloth.shear = p.shear;
  cloth.bend = p.bend;
  cloth.pinned_corners = p.pinned_corners;
  cloth.pinned_indices = p.pinned;
  return make_spring_system(make_cloth(cloth),
                            spring_effect_model(shared_forces, shared_planes, shared_colliders, p.gravity, p.drag),
                            placement.velocity);
}

}  // namespace plume
