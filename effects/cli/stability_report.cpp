#include "effects/cli/stability_report.hpp"

#include <algorithm>

#include "systems/mechanical_energy.hpp"

namespace plume::cli {

StabilityReport::StabilityReport(std::FILE* out, const World& world)
    : out_(out), first_blow_up_(world.effects().size()) {
  std::fprintf(out_, "%-8s %11s  %-16s %11s %16s  %s\n", "step", "time", "effect", "max_stretch", "energy_J", "finite");
}

void StabilityReport::write(const World& world) {
  const std::span<const Effect> effects = world.effects();
  for (std::size_t e = 0; e < effects.size(); ++e) {
    double stretch = 0.0, energy = 0.0;
    bool finite = true, any = false, springs = false;
    for (const EffectLayer& layer : effects[e].layers()) {
      if (!layer.system) continue;
      const ParticleSystem& system = *layer.system;
      any = true;
      springs = springs || !system.model().springs.empty();
      const double s = max_spring_stretch(system);
      if (!(s <= stretch)) stretch = s;  // NaN is kept, so it shows
      energy += mechanical_energy(system).total();
      finite = finite && state_is_finite(system.pool());
    }
    if (!any) continue;
    if ((!finite || !(stretch <= kBlownStretch)) && !first_blow_up_[e]) {
      first_blow_up_[e] = BlowUp{world.steps_taken(), finite, stretch};
    }
    char stretch_text[32] = "-";
    if (springs) std::snprintf(stretch_text, sizeof stretch_text, "%.6g", stretch);
    std::fprintf(out_, "%-8zu %11.6g  %-16s %11s %16.6g  %s\n", world.steps_taken(), world.time(),
                 effects[e].name().c_str(), stretch_text, energy, finite ? "yes" : "no");
  }
}

void StabilityReport::finish(const World& world) {
  const std::span<const Effect> effects = world.effects();
  for (std::size_t e = 0; e < effects.size(); ++e) {
    if (const auto& b = first_blow_up_[e]) {
      char what[64];
      if (b->finite) {
        std::snprintf(what, sizeof what, "a spring at %.3g times its rest length", b->stretch);
      } else {
        std::snprintf(what, sizeof what, "a state that is not finite");
      }
      std::fprintf(out_, "blew up    %s: %s at step %llu (try a smaller --dt or implicit_euler)\n",
                   effects[e].name().c_str(), what, static_cast<unsigned long long>(b->step));
    }
  }
}

}  // namespace plume::cli
