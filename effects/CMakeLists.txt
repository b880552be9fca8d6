# The simulation's share of effects/: scene reading, the presets and the World, all in
# Plume::engine.
target_sources(plume_engine PRIVATE
  presets/cloth_effect.cpp
  presets/effect_builder.cpp
  presets/effect_types.cpp
  presets/emitter_effect.cpp
  presets/fire_preset.cpp
  presets/fireworks_preset.cpp
  presets/fluid_effect.cpp
  presets/jello_effect.cpp
  presets/on_collision.cpp
  presets/particles_effect.cpp
  presets/preset_catalogue.cpp
  presets/shared_forces.cpp
  presets/smoke_preset.cpp
  presets/snow_preset.cpp
  scene/closest_match.cpp
  scene/collider_parsers.cpp
  scene/grey_png.cpp
  scene/level_set_file.cpp
  scene/effect_spec.cpp
  scene/json_document.cpp
  scene/json_reader.cpp
  scene/parameter_values.cpp
  scene/physics_parsers.cpp
  scene/scene.cpp
  scene/scene_data.cpp
  scene/tableau_file.cpp
  scene/text_file.cpp
  scene/trail_values.cpp
  world/camera_view.cpp
  world/collider_mesh.cpp
  world/effect.cpp
  world/effect_rules.cpp
  world/fault_policy.cpp
  world/particle_budget.cpp
  world/world.cpp
  world/step_clock.cpp
  world/world_impl.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/showcase_scene.cpp)

# The showcase scene is compiled in from scenes/showcase.json, so that `plume render` with
# no scene needs no file beside it; editing the JSON reconfigures and rebuilds it.
set(showcase_json ${PROJECT_SOURCE_DIR}/scenes/showcase.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${showcase_json})
file(READ ${showcase_json} PLUME_SHOWCASE_JSON)
configure_file(scene/showcase_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/showcase_scene.cpp @ONLY)

if(plume_with_render)
  add_subdirectory(render)
endif()
if(plume_with_cli)
  add_subdirectory(cache)
  add_subdirectory(checkpoint)
  add_subdirectory(cli)
endif()
if(plume_with_examples)
  add_subdirectory(examples)
endif()
