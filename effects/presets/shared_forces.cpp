#include "effects/presets/shared_forces.hpp"

#include <algorithm>

namespace plume {
namespace {

bool is_gravity(const ForceField& f) { return std::holds_alternative<Gravity>(f); }

std::string times(std::size_t n) { return n == 1 ? "once" : std::to_string(n) + " times"; }

}  // namespace

std::size_t gravity_count(std::span<const ForceField> forces) {
  return static_cast<std::size_t>(std::count_if(forces.begin(), forces.end(), is_gravity));
}

std::vector<ForceField> preset_forces(std::span<const ForceField> shared, std::span<const ForceField> own) {
  const bool scene_gives_gravity = gravity_count(shared) > 0;
  std::vector<ForceField> forces(shared.begin(), shared.end());
  for (const ForceField& f : own) {
    if (!(scene_gives_gravity && is_gravity(f))) forces.push_back(f);
  }
  return forces;
}

std::vector<std::string> gravity_warnings(const GravitySources& s) {
  std::vector<std::string> warnings;
  const bool dropped = s.own_is_preset && s.scene > 0 && s.own > 0;
  if (dropped) {
    warnings.emplace_back(
        "gravity is given by the scene's \"forces\" and by the effect's own \"gravity\": the scene's acts and the "
        "effect's is dropped (a preset's own gravity applies only where the scene lists none)");
  }
  const std::size_t own_acting = dropped ? 0 : s.own;
  if (s.scene + own_acting > 1) {
    std::string where;
    if (s.scene > 0) where = times(s.scene) + " in the scene's \"forces\"";
    if (own_acting > 0) {
      if (!where.empty()) where += ", ";
      where += times(own_acting) + " in the effect's own \"forces\"";
    }
    warnings.push_back("gravity acts " + times(s.scene + own_acting) + ", adding up (" + where +
                       "): forces the scene file lists all act as written; only a preset's own gravity gives way "
                       "to the scene's");
  }
  return warnings;
}

}  // namespace plume
