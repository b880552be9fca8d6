#include "effects/cli/check_command.hpp"

#include <cmath>
#include <string>

#include "effects/cli/clip_length.hpp"
#include "effects/cli/report_format.hpp"
#include "effects/presets/effect_builder.hpp"
#include "effects/presets/effect_types.hpp"
#include "effects/presets/preset_catalogue.hpp"
#include "effects/scene/float3_conversion.hpp"
#include "effects/scene/scene_data.hpp"
#include "effects/world/particle_budget.hpp"
#include "systems/fluid/sph_fluid.hpp"

namespace plume::cli {
namespace {

std::string vec(const Vec3f& v) {
  char text[96];
  std::snprintf(text, sizeof text, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return text;
}

std::string window(const EffectPlacement& p) {
  char text[96];
  if (std::isinf(p.end)) {
    std::snprintf(text, sizeof text, "from %g s on", p.start);
  } else {
    std::snprintf(text, sizeof text, "from %g s to %g s", p.start, p.end);
  }
  return text;
}

}  // namespace

void check(const CheckOptions& options, std::FILE* out) {
  const SceneData scene = load_scene_data(options.scene);
  const SceneContext context{scene.forces, scene.planes, scene.dt, scene.seed, scene.colliders};
  std::fprintf(out, "scene      %s: valid\n", options.scene.c_str());
  std::fprintf(out, "steps      %llu of %.6g s (%.6g s), %s, seed %llu, %g fps\n",
               static_cast<unsigned long long>(scene.steps), scene.dt, static_cast<double>(scene.steps) * scene.dt,
               std::string(name(scene.integrator)).c_str(), static_cast<unsigned long long>(scene.seed), scene.fps);
  // What `plume render` draws by default, for a render farm to split into frame ranges.
  std::fprintf(out, "clip       %.0f frames at %g fps (plume render's default)\n",
               clip_frames(static_cast<double>(scene.steps) * scene.dt, scene.fps), scene.fps);
  const Camera& c = scene.camera;
  std::fprintf(out, "camera     eye %s, target %s, up %s, fov %g\n", vec(to_vec3f(c.eye)).c_str(), vec(to_vec3f(c.target)).c_str(),
               vec(to_vec3f(c.up)).c_str(), c.fov_degrees);
  std::fprintf(out, "shared     %zu forces, %zu planes\n", scene.forces.size(), scene.planes.size());
  std::fprintf(out, "effects    %zu\n", scene.effects.size());
  // Warnings come before the effects' details, so a long scene does not bury them.
  for (const EffectSpec& description : scene.effects) {
    for (const std::string& w : gravity_warnings(gravity_sources(description, scene.forces))) {
      std::fprintf(out, "warning    %s (%s): %s\n", description.name.c_str(), description.type.c_str(), w.c_str());
    }
  }
  for (const EffectSpec& description : scene.effects) {
    const Effect effect = build_effect(description, context);
    std::fprintf(out, "\n%s (%s)", effect.name().c_str(), effect.type().c_str());
    const Placed placed = find_effect_type(effect.type())->placed;
    if (placed == Placed::position) {
      // Built with the scene and stepped to the end: a place, but no window or blend.
      std::fprintf(out, " at %s", vec(effect.placement().position).c_str());
    } else if (placed == Placed::window) {
      std::fprintf(out, " at %s, %s, blend %s", vec(effect.placement().position).c_str(),
                   window(effect.placement()).c_str(), std::string(name(effect.blend())).c_str());
    }
    std::fprintf(out, "\n");
    for (const EffectLayer& layer : effect.layers()) {
      // A particles effect is spawned already; a preset's pools exist only as blueprints.
      const ParticleSystem* system = layer.system ? &*layer.system : nullptr;
      const std::size_t capacity = system ? system->pool().capacity() : layer.blueprint.pool.capacity;
      const std::size_t bytes = system ? system->pool().bytes()
                                       : static_cast<std::size_t>(pool_bytes_per_particle(layer.blueprint.pool.groups) *
                                                                  static_cast<double>(capacity));
      const ParticleModel& model = system ? system->model() : layer.blueprint.model;
      std::fprintf(out, "  pool %-9s %zu particles, %s, %zu forces, %zu planes\n", layer.blueprint.name.c_str(),
                   capacity, megabytes(bytes).c_str(), model.forces.size() + model.interactions.size(),
                   model.planes.size());
      if (const SphFluid* fluid = system ? system->fluid() : nullptr) {
        // The fluid's own step: how many substeps its sound speed needs inside the scene's.
        std::fprintf(out, "  fluid     SPH, sound speed %.3g m/s: %d substeps of %.3g s a step (stable to %.3g s)\n",
                     static_cast<double>(fluid->sound_speed()), fluid->substeps(scene.dt),
                     scene.dt / fluid->substeps(scene.dt), fluid->max_stable_step());
      }
    }
    for (const ParameterValue& p : parameter_values(description)) {
      std::fprintf(out, "  %-22s %s\n", std::string(p.name).c_str(), p.value.dump().c_str());
    }
  }
}

}  // namespace plume::cli
