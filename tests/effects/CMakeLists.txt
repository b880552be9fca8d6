plume_test_binary(plume_effects_tests
  closest_match_test.cpp
  json_document_test.cpp
  scene_test.cpp
  scene_errors_test.cpp
  particle_budget_test.cpp
  world_test.cpp
  cli_test.cpp)
target_link_libraries(plume_effects_tests PRIVATE plume::effects)
# The end-to-end tests run the built program on the example scenes.
add_dependencies(plume_effects_tests plume)
target_compile_definitions(plume_effects_tests PRIVATE
  PLUME_EXECUTABLE="$<TARGET_FILE:plume>"
  PLUME_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
