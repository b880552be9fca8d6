#pragma once
// Plume's own way past the public Scene and EffectDescription to what they hold: the
// World, the plume program and the scene tests read and build SceneData and EffectSpec;
// a host sees only the public classes.
#include <nlohmann/json.hpp>

#include <plume/effect_description.hpp>
#include <plume/scene.hpp>

#include "effects/scene/effect_spec.hpp"
#include "effects/scene/scene_data.hpp"

namespace plume {

// What an EffectDescription holds: the entry as a scene file would give it, and what it reads as.
struct EffectDescription::Impl {
  nlohmann::json entry;
  EffectSpec spec;
};

struct SceneAccess {
  static const SceneData& data(const Scene& scene) noexcept { return *scene.data_; }
  static SceneData& data(Scene& scene) noexcept { return *scene.data_; }
  static Scene scene(SceneData data);
  static const EffectSpec& spec(const EffectDescription& description) noexcept { return description.impl_->spec; }
  // `entry` is the scene-file entry that `spec` was read from.
  static EffectDescription description(nlohmann::json entry, EffectSpec spec) {
    return EffectDescription(std::make_unique<EffectDescription::Impl>(EffectDescription::Impl{std::move(entry), std::move(spec)}));
  }
};

}  // namespace plume
