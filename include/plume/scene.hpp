#pragma once
// A scene: the effects to build and the settings to step them with, read from a JSON file
// (README: Scene files) or made in code.
//
//   plume::Scene scene = plume::load_scene("campfire.json");       // throws SceneError
//   plume::Scene empty;                                            // every setting at its default
//   empty.add_effect(plume::describe_effect("snow", "snowfall"));
//
// A Scene is a value: copy it to build several Worlds from one file.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include <plume/camera.hpp>
#include <plume/effect_description.hpp>
#include <plume/scene_error.hpp>

namespace plume {

struct SceneData;

class Scene {
 public:
  Scene();  // a step of 1/240 s at 60 fps, symplectic Euler, seed 1, no effects
  Scene(const Scene& other);
  Scene(Scene&& other) noexcept;
  Scene& operator=(const Scene& other);
  Scene& operator=(Scene&& other) noexcept;
  ~Scene();

  [[nodiscard]] double dt() const noexcept;     // s per step
  [[nodiscard]] double fps() const noexcept;    // frames per second a renderer or game loop advances by
  [[nodiscard]] std::uint64_t seed() const noexcept;
  [[nodiscard]] std::uint64_t steps() const noexcept;  // what `plume simulate` runs unless told otherwise
  [[nodiscard]] int threads() const noexcept;   // what `plume` runs with unless told otherwise (0: all cores)
  [[nodiscard]] std::string_view integrator() const noexcept;  // "symplectic_euler", "rk4", ...
  [[nodiscard]] const Camera& camera() const noexcept;
  [[nodiscard]] std::size_t effect_count() const noexcept;
  [[nodiscard]] std::string_view effect_name(std::size_t i) const;  // in scene order
  [[nodiscard]] std::string_view effect_type(std::size_t i) const;

  // Throws std::invalid_argument for a step that is not a positive finite number.
  void set_dt(double dt);
  void set_seed(std::uint64_t seed) noexcept;
  // Throws SceneError naming the integrators for an unknown name.
  void set_integrator(std::string_view name);
  // Adds an effect after the scene's own; throws SceneError when its name is taken.
  void add_effect(EffectDescription effect);

 private:
  friend struct SceneAccess;
  std::unique_ptr<SceneData> data_;
};

// Reads a scene from JSON text; `source_name` names it in error messages. Any problem
// throws a SceneError naming the source and the JSON path.
Scene parse_scene(std::string_view text, std::string_view source_name);

// Reads a scene file. An unreadable file throws SceneError
// `cannot read scene file "x.json": No such file or directory`.
Scene load_scene(std::string_view path);

}  // namespace plume
