#pragma once
// Reading what acts on particles, the same at the scene's top level (applies to every
// effect) and inside one effect:
//   "forces": [{"type": "gravity", "g": [0, -9.81, 0]}, {"type": "drag", "k": 0.1}, ...]
//   "planes": [{"point": [0, 0, 0], "normal": [0, 1, 0], "restitution": 0.5}]
// Every field but a force's "type" defaults to the value of the core struct it fills.
#include <vector>

#include "core/forces/force_field.hpp"
#include "core/forces/interaction_force.hpp"
#include "core/plane_collider.hpp"
#include "effects/scene/json_reader.hpp"

namespace plume {

// The fields of a "forces" array; a force between particles (separation, flocking) fails
// here: it acts within one effect, so it belongs in that effect's own forces.
std::vector<ForceField> parse_forces(const JsonNode& array);
// An effect's own "forces": its fields, and the forces between its particles
//   {"type": "separation", "radius": r, "stiffness": k}
//   {"type": "flocking", "radius": r, "separation": a, "alignment": b, "cohesion": c, "max_speed": s}
struct EffectForces {
  std::vector<ForceField> fields;
  std::vector<InteractionForce> interactions;
};
EffectForces parse_effect_forces(const JsonNode& array);
std::vector<Plane> parse_planes(const JsonNode& array);

}  // namespace plume
