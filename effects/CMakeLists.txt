add_library(plume_effects
  camera_view.cpp
  closest_match.cpp
  cloth_effect.cpp
  effect.cpp
  effect_builder.cpp
  effect_description.cpp
  effect_rules.cpp
  emitter_effect.cpp
  fault_policy.cpp
  fire_preset.cpp
  fireworks_preset.cpp
  jello_effect.cpp
  json_document.cpp
  json_reader.cpp
  parameter_values.cpp
  particle_budget.cpp
  particles_effect.cpp
  physics_parsers.cpp
  preset_catalogue.cpp
  program_on_path.cpp
  scene.cpp
  smoke_preset.cpp
  snow_preset.cpp
  tableau_file.cpp
  text_file.cpp
  world.cpp
  render/contact_sheet.cpp
  render/depth_sort.cpp
  render/gl_context.cpp
  render/gl_program.cpp
  render/png_file.cpp
  render/renderer.cpp
  render/video_encoder.cpp
  render/view_transform.cpp
  render/world_render_scene.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/showcase_scene.cpp)
add_library(plume::effects ALIAS plume_effects)
target_link_libraries(plume_effects PUBLIC plume::emitters nlohmann_json::nlohmann_json
                      PRIVATE plume_osmesa PNG::PNG)

# The showcase scene is compiled in from scenes/showcase.json, so that `plume render` with
# no scene needs no file beside it; editing the JSON reconfigures and rebuilds it.
set(showcase_json ${PROJECT_SOURCE_DIR}/scenes/showcase.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${showcase_json})
file(READ ${showcase_json} PLUME_SHOWCASE_JSON)
configure_file(showcase_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/showcase_scene.cpp @ONLY)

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
target_link_libraries(plume PRIVATE plume::effects)
target_compile_definitions(plume PRIVATE PLUME_VERSION="${PROJECT_VERSION}")
set_target_properties(plume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The game loop that workload W5 measures, and the example program that prints its frame
# times (effects/examples/).
add_library(plume_game_loop_demo STATIC examples/game_loop_demo.cpp)
target_link_libraries(plume_game_loop_demo PUBLIC plume::effects)
add_executable(plume_game_loop examples/game_loop.cpp)
target_link_libraries(plume_game_loop PRIVATE plume_game_loop_demo)
set_target_properties(plume_game_loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
