# The game loop that workload W5 measures, and the example program that prints its frame
# times.
add_library(plume_game_loop_demo STATIC game_loop_demo.cpp)
target_link_libraries(plume_game_loop_demo PUBLIC plume::engine_internals)
if(PLUME_BUILD_EXAMPLES)
  add_executable(plume_game_loop game_loop.cpp)
  target_link_libraries(plume_game_loop PRIVATE plume_game_loop_demo)
  set_target_properties(plume_game_loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
