# The World through its public API alone, as a game uses it: these tests include only
# <plume/...> and the test support under tests/, link only Plume::engine, and configuring
# fails if one of them reaches into Plume's internals.
set(plume_world_test_sources
  world/effect_window_test.cpp
  world/step_allocation_test.cpp
  world/world_advance_test.cpp
  world/world_budget_test.cpp
  world/world_colliders_test.cpp
  world/world_collision_events_test.cpp
  world/world_culling_test.cpp
  world/world_guard_test.cpp
  world/world_test.cpp
  world/world_triggers_test.cpp
)
foreach(source IN LISTS plume_world_test_sources)
  file(STRINGS ${source} quoted_includes REGEX "^#include \"")
  foreach(include IN LISTS quoted_includes)
    if(NOT include MATCHES "^#include \"tests/")
      message(FATAL_ERROR "tests/effects/${source}: ${include}: World tests include only <plume/...>")
    endif()
  endforeach()
endforeach()
plume_test_binary(plume_world_tests ${plume_world_test_sources} ../core/allocation_counter.cpp)
target_link_libraries(plume_world_tests PRIVATE Plume::engine)
# allocation_counter.cpp counts the binary's mallocs, for the step-allocates-nothing check.
target_link_options(plume_world_tests PRIVATE "LINKER:--wrap=malloc")
# The guard tests run the built program too.
plume_tests_run_the_program(plume_world_tests)

# Scene reading, the presets, the World's parts, the program and the renderer, with their internals.
plume_test_binary(plume_effects_tests
  scene/closest_match_test.cpp
  scene/collider_scene_test.cpp
  scene/sdf_collider_test.cpp
  scene/level_set_files.cpp
  scene/json_document_test.cpp
  scene/scene_test.cpp
  scene/scene_errors_test.cpp
  scene/interaction_scene_errors_test.cpp
  world/particle_budget_test.cpp
  cli/cli_test.cpp
  presets/presets_test.cpp
  world/camera_view_test.cpp
  world/collider_mesh_test.cpp
  presets/preset_scene_test.cpp
  cli/effects_cli_test.cpp
  presets/spring_effects_test.cpp
  ../core/allocation_counter.cpp
  scene/tableau_file_test.cpp
  cli/accuracy_command_test.cpp
  cli/render_command_test.cpp
  cli/output_folder_test.cpp
  cli/particle_cache_test.cpp
  cli/interrupted_run_test.cpp
  cli/write_failure_test.cpp
  checkpoint/world_checkpoint_test.cpp
  cli/checkpoint_cli_test.cpp
  cli/frame_range_cli_test.cpp
  cli/render_from_cache_test.cpp
  scene/showcase_scene_test.cpp
  render/clip_renderer_test.cpp
  render/contact_sheet_test.cpp
  render/depth_sort_test.cpp
  render/frame_pipeline_test.cpp
  render/hdr_frame_test.cpp
  render/png_file_test.cpp
  render/renderer_test.cpp
  render/shadow_grid_test.cpp
  render/sprite_looks_test.cpp
  render/sprite_textures_test.cpp
  render/soft_particle_test.cpp
  render/spring_surface_test.cpp
  render/stretched_sprite_test.cpp
  render/surface_shading_test.cpp
  render/trail_ribbon_test.cpp
  render/motion_blur_test.cpp)
target_link_libraries(plume_effects_tests PRIVATE plume::engine_internals plume::checkpoint Plume::render OpenVDB::openvdb)
# allocation_counter.cpp counts the binary's mallocs, for the step-allocates-nothing check.
target_link_options(plume_effects_tests PRIVATE "LINKER:--wrap=malloc")
plume_tests_run_the_program(plume_effects_tests)
