add_executable(plume_bench
  main.cpp
  accuracy_peers_bench.cpp
  w1_peers_bench.cpp
  w1_rain_bench.cpp
  w2_fireworks_bench.cpp
  w3_curl_bench.cpp
  w4_cloth_bench.cpp
  w5_game_loop_bench.cpp
  w6_render_bench.cpp
  w7_colliders_bench.cpp
  w8_interaction_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/allocation_counter.cpp
  ${PROJECT_SOURCE_DIR}/tests/effects/scene/level_set_files.cpp)
# OSMesa: W6's bare draw calls OpenGL itself; Boost: the W1 and accuracy peers run Odeint;
# OpenVDB: W7/sdf writes its level set with OpenVDB's tools (the tests' level_set_files.cpp).
target_link_libraries(plume_bench PRIVATE
  plume::engine_internals Plume::render plume::accuracy plume_game_loop_demo benchmark::benchmark
  OSMesa::OSMesa Boost::headers OpenVDB::openvdb)
# W1/odeint_rk4_omp: Odeint's OpenMP algebra, where the compiler has OpenMP.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_sources(plume_bench PRIVATE w1_odeint_omp_bench.cpp)
  target_link_libraries(plume_bench PRIVATE OpenMP::OpenMP_CXX)
endif()
# W5 counts heap allocations with the test suite's counter, which wraps malloc.
target_link_options(plume_bench PRIVATE "LINKER:--wrap=malloc")
set_target_properties(plume_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The largest stable step of each integrator on W4, and what a simulated second costs there.
add_executable(plume_w4_stability w4_stability.cpp)
target_link_libraries(plume_w4_stability PRIVATE plume::engine_internals)
set_target_properties(plume_w4_stability PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# W1/euler throughput against N, drawn from plume_bench's JSON report (bench/README.md).
add_executable(plume_throughput_plot throughput_plot.cpp)
target_link_libraries(plume_throughput_plot PRIVATE nlohmann_json::nlohmann_json plume::options)
set_target_properties(plume_throughput_plot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
