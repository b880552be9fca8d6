plume_test_binary(plume_effects_tests
  closest_match_test.cpp
  json_document_test.cpp
  scene_test.cpp
  scene_errors_test.cpp
  particle_budget_test.cpp
  world_test.cpp
  cli_test.cpp
  presets_test.cpp
  effect_window_test.cpp
  world_advance_test.cpp
  world_budget_test.cpp
  world_culling_test.cpp
  world_guard_test.cpp
  world_triggers_test.cpp
  preset_scene_test.cpp
  effects_cli_test.cpp
  step_allocation_test.cpp
  spring_effects_test.cpp
  ../core/allocation_counter.cpp
  tableau_file_test.cpp
  accuracy_command_test.cpp
  render_command_test.cpp
  output_folder_test.cpp
  showcase_scene_test.cpp
  render/contact_sheet_test.cpp
  render/depth_sort_test.cpp
  render/png_file_test.cpp
  render/renderer_test.cpp)
target_link_libraries(plume_effects_tests PRIVATE plume::effects)
# allocation_counter.cpp counts the binary's mallocs, for the step-allocates-nothing check.
target_link_options(plume_effects_tests PRIVATE "LINKER:--wrap=malloc")
# The end-to-end tests run the built program on the example scenes.
add_dependencies(plume_effects_tests plume)
target_compile_definitions(plume_effects_tests PRIVATE
  PLUME_EXECUTABLE="$<TARGET_FILE:plume>"
  PLUME_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
