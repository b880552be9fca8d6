#include "effects/cli/stability_report.hpp"

#include <algorithm>
#include <string>

namespace plume::cli {

StabilityReport::StabilityReport(std::FILE* out, const World& world)
    : out_(out), first_blow_up_(world.slot_count()) {
  std::fprintf(out_, "%-8s %11s  %-16s %11s %16s  %s\n", "step", "time", "effect", "max_stretch", "energy_J", "finite");
}

void StabilityReport::write(const World& world) {
  for (std::size_t e = 0; e < first_blow_up_.size(); ++e) {
    const EffectStats effect = world.slot_stats(e);
    const std::optional<EffectEnergy> energy = world.energy(effect.handle);
    if (!energy) continue;
    const double stretch = energy->max_spring_stretch;
    if ((!energy->finite || !(stretch <= kBlownStretch)) && !first_blow_up_[e]) {
      first_blow_up_[e] = BlowUp{world.steps_taken(), energy->finite, stretch};
    }
    char stretch_text[32] = "-";
    if (energy->has_springs) std::snprintf(stretch_text, sizeof stretch_text, "%.6g", stretch);
    std::fprintf(out_, "%-8zu %11.6g  %-16s %11s %16.6g  %s\n", world.steps_taken(), world.time(),
                 std::string(effect.name).c_str(), stretch_text, energy->total(), energy->finite ? "yes" : "no");
  }
}

void StabilityReport::finish(const World& world) {
  for (std::size_t e = 0; e < first_blow_up_.size(); ++e) {
    if (const auto& b = first_blow_up_[e]) {
      char what[64];
      if (b->finite) {
        std::snprintf(what, sizeof what, "a spring at %.3g times its rest length", b->stretch);
      } else {
        std::snprintf(what, sizeof what, "a state that is not finite");
      }
      std::fprintf(out_, "blew up    %s: %s at step %llu (try a smaller --dt or implicit_euler)\n",
                   std::string(world.slot_stats(e).name).c_str(), what, static_cast<unsigned long long>(b->step));
    }
  }
}

}  // namespace plume::cli
