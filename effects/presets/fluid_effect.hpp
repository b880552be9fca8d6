#pragma once
// The "fluid" effect: a block of liquid, simulated by weakly compressible SPH
// (systems/fluid/sph_fluid.hpp), colliding with the scene's planes and its own:
//   {"type": "fluid", "name": "water", "block": {"min": [0, 0, 0], "max": [0.1, 0.2, 0.04]},
//    "spacing": 0.01, "rest_density": 1000, "viscosity": 0.001, "artificial_viscosity": 0.05,
//    "sound_speed": 0, "gravity": [0, -9.81, 0], "planes": [...]}
// The block fills with particles `spacing` apart (one per spacing^3 cell, at its centre).
// Defaults as FluidParameters; sound_speed 0 picks ten times the fastest free fall over the
// block's height. A gravity in the scene's forces replaces the fluid's own; the scene's other
// fields do not act on a fluid. It substeps itself where its sound speed needs it, which
// `plume check` reports. Built with the scene and stepped until the end.
#include <span>
#include <vector>

#include "core/forces/force_field.hpp"
#include "core/plane_collider.hpp"
#include "effects/scene/json_reader.hpp"
#include "systems/fluid/fluid_parameters.hpp"
#include "systems/particle_system.hpp"

namespace plume {

struct FluidEffect {
  FluidParameters parameters;
  std::vector<Plane> planes;  // its own, beside the scene's
};

// Reads a "fluid" entry: an inverted block, a spacing that is not positive or that would
// make more particles than the machine holds fail at their JSON paths.
FluidEffect parse_fluid_effect(const JsonObject& o);

ParticleSystem build_fluid_system(const FluidEffect& effect, std::span<const ForceField> shared_forces,
                                  std::span<const Plane> shared_planes);

}  // namespace plume
