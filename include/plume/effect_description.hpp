#pragma once
// One effect as a scene file's "effects" entry describes it, for a World built or extended
// in code: a type, a name, and the parameters that differ from the type's defaults.
//
//   plume::EffectDescription smoke = plume::describe_effect("smoke", "chimney");
//   smoke.set("rate", 3000).set("position", {0, 5, 0}).set("wind", {1, 0, 0});
//   world.prepare(smoke);             // or scene.add_effect(smoke) before the World is made
//
// Every set() is read exactly as the same key in a scene file would be, with the same checks:
// an unknown key or a bad value throws SceneError naming the effect and the key, and the
// description keeps its values from before the call.
#include <memory>
#include <string_view>

#include <plume/float3.hpp>

namespace plume {

struct EffectSpec;
struct SceneAccess;

class EffectDescription {
 public:
  EffectDescription(const EffectDescription& other);
  EffectDescription(EffectDescription&& other) noexcept;
  EffectDescription& operator=(const EffectDescription& other);
  EffectDescription& operator=(EffectDescription&& other) noexcept;
  ~EffectDescription();

  [[nodiscard]] std::string_view name() const noexcept;
  [[nodiscard]] std::string_view type() const noexcept;

  // A number ("rate", "start", "max_particles": whole numbers are read as integers).
  EffectDescription& set(std::string_view key, double value);
  // A point or vector ("position", "velocity", "wind").
  EffectDescription& set(std::string_view key, Float3 value);
  // Any value as JSON text, for what the overloads above do not cover:
  //   set_json("colour", "[[0, 1, 0.5, 0], [1, 0.2, 0.2, 0.2]]").
  EffectDescription& set_json(std::string_view key, std::string_view json);

 private:
  friend struct SceneAccess;
  struct Impl;
  explicit EffectDescription(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// An effect of `type` with every parameter at its default. An empty name gives "<type>0".
// Throws SceneError for an unknown type or a bad name, and for "particles", which needs a
// source no default gives.
EffectDescription describe_effect(std::string_view type, std::string_view name = {});

}  // namespace plume
