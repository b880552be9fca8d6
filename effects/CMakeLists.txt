# The simulation: scene reading, the presets and the World.
add_library(plume_effects
  presets/cloth_effect.cpp
  presets/effect_builder.cpp
  presets/effect_types.cpp
  presets/emitter_effect.cpp
  presets/fire_preset.cpp
  presets/fireworks_preset.cpp
  presets/jello_effect.cpp
  presets/particles_effect.cpp
  presets/preset_catalogue.cpp
  presets/shared_forces.cpp
  presets/smoke_preset.cpp
  presets/snow_preset.cpp
  scene/closest_match.cpp
  scene/effect_spec.cpp
  scene/json_document.cpp
  scene/json_reader.cpp
  scene/parameter_values.cpp
  scene/physics_parsers.cpp
  scene/scene.cpp
  scene/scene_data.cpp
  scene/tableau_file.cpp
  scene/text_file.cpp
  world/camera_view.cpp
  world/effect.cpp
  world/effect_rules.cpp
  world/fault_policy.cpp
  world/particle_budget.cpp
  world/world.cpp
  world/world_impl.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/showcase_scene.cpp)
add_library(plume::effects ALIAS plume_effects)
target_link_libraries(plume_effects PUBLIC plume::emitters nlohmann_json::nlohmann_json)

# Clips: the OSMesa renderer, PNG frames and contact sheets, the ffmpeg pipe.
add_library(plume_render
  render/contact_sheet.cpp
  render/depth_sort.cpp
  render/gl_context.cpp
  render/gl_program.cpp
  render/png_file.cpp
  render/program_on_path.cpp
  render/renderer.cpp
  render/video_encoder.cpp
  render/view_transform.cpp)
add_library(plume::render ALIAS plume_render)
target_link_libraries(plume_render PUBLIC plume::effects PRIVATE plume_osmesa PNG::PNG)

# The showcase scene is compiled in from scenes/showcase.json, so that `plume render` with
# no scene needs no file beside it; editing the JSON reconfigures and rebuilds it.
set(showcase_json ${PROJECT_SOURCE_DIR}/scenes/showcase.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${showcase_json})
file(READ ${showcase_json} PLUME_SHOWCASE_JSON)
configure_file(scene/showcase_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/showcase_scene.cpp @ONLY)

# The plume program, built at the top of the build tree (build/plume) where scripts and
# the end-to-end tests expect it.
add_executable(plume
  cli/main.cpp
  cli/accuracy_arguments.cpp
  cli/accuracy_command.cpp
  cli/accuracy_report.cpp
  cli/arguments.cpp
  cli/atomic_output_file.cpp
  cli/check_command.cpp
  cli/csv_dump.cpp
  cli/effects_command.cpp
  cli/option_values.cpp
  cli/render_arguments.cpp
  cli/render_command.cpp
  cli/render_progress.cpp
  cli/simulate_command.cpp
  cli/simulation_fault.cpp
  cli/staging_folder.cpp
  cli/stability_report.cpp
  cli/usage.cpp
  cli/work_precision_plot.cpp)
target_link_libraries(plume PRIVATE plume::render)
target_compile_definitions(plume PRIVATE PLUME_VERSION="${PROJECT_VERSION}")
set_target_properties(plume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The game loop that workload W5 measures, and the example program that prints its frame
# times (effects/examples/).
add_library(plume_game_loop_demo STATIC examples/game_loop_demo.cpp)
target_link_libraries(plume_game_loop_demo PUBLIC plume::effects)
add_executable(plume_game_loop examples/game_loop.cpp)
target_link_libraries(plume_game_loop PRIVATE plume_game_loop_demo)
set_target_properties(plume_game_loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
