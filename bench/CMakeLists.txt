add_executable(plume_bench
  main.cpp
  accuracy_peers_bench.cpp
  w1_rain_bench.cpp
  w2_fireworks_bench.cpp)
target_link_libraries(plume_bench PRIVATE plume::effects benchmark::benchmark)
set_target_properties(plume_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
