#include "effects/cli/effects_command.hpp"

#include <algorithm>
#include <string>

#include "effects/presets/preset_catalogue.hpp"

namespace plume::cli {

void list_effects(std::FILE* out) {
  std::fprintf(out,
               "Effect types of a scene's \"effects\" (the keys an entry takes besides its type):\n"
               "  particles  a fixed set of particles, given or generated (README: Scene files)\n"
               "  smoke, fire, snow, fireworks  presets: \"name\", \"position\", \"velocity\", \"start\", "
               "\"end\", then any parameter below to override its default\n"
               "  cloth, jello  spring-mass effects: \"name\", \"position\" (cloth: its top-left particle; jello: "
               "its lowest corner), \"velocity\" (at the start), then any parameter below\n");
  for (const PresetEntry& preset : preset_catalogue()) {
    std::fprintf(out, "\n%s: %s\n", std::string(preset.type).c_str(), std::string(preset.summary).c_str());
    std::size_t width = 0;
    for (const ParameterValue& p : preset.defaults) width = std::max(width, p.name.size());
    for (const ParameterValue& p : preset.defaults) {
      std::fprintf(out, "  %-*s  %s\n  %-*s    %s\n", static_cast<int>(width), std::string(p.name).c_str(),
                   p.value.dump().c_str(), static_cast<int>(width), "", std::string(p.meaning).c_str());
    }
  }
}

}  // namespace plume::cli
