#pragma once
// One rule for a field given twice, the scene's "forces" and a preset's own:
//
//   A preset's own gravity (its default or its "gravity" parameter) applies only where the
//   scene's "forces" list none; where they list one, the scene's acts instead.
//
// Why gravity alone: gravity is the world's, one acceleration for every particle in it, so
// the scene's and the preset's are the same field and together would pull at 2 g. Every
// other field a preset brings describes how its own particles meet the air: a flake's
// drag k = 8 towards the wind (snow's "wind" is its drag, f = k (w - v)), a spark's drag,
// the lift of hot smoke, eddies of its own size. The scene's drag, wind or turbulence act
// on top of those, as forces add: replacing snow's wind with a scene's light breeze meant
// for a banner would also drop the flakes' drag and leave them falling at almost 1 g, and
// two winds of different speeds or gusts (a breeze and a draught) are a field no one wind
// gives.
//
// Forces written out in the scene file, in its "forces" or in a particles effect's own, all
// act as written: a list is taken at its word. `plume check` warns wherever gravity would
// still act more than once, and wherever the rule drops a preset's gravity.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/forces/force_field.hpp"

namespace plume {

[[nodiscard]] std::size_t gravity_count(std::span<const ForceField> forces);

// What acts on one layer of a preset: the scene's forces, then the preset's own, less the
// preset's gravity where the scene lists one.
[[nodiscard]] std::vector<ForceField> preset_forces(std::span<const ForceField> shared,
                                                    std::span<const ForceField> own);

// The gravities that reach an effect, and where they come from.
struct GravitySources {
  std::size_t scene = 0;  // in the scene's "forces"
  std::size_t own = 0;    // the effect's own
  bool own_is_preset = false;  // a preset's, which gives way to the scene's; else a particles effect's list
};

// The warnings `plume check` prints for an effect: that the rule drops the preset's gravity,
// or that gravity acts more than once. None where gravity acts at most once and nothing was
// dropped.
[[nodiscard]] std::vector<std::string> gravity_warnings(const GravitySources& sources);

}  // namespace plume
