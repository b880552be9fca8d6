plume_test_binary(plume_emitters_tests
  rain_block_test.cpp
  emission_rate_test.cpp
  spawn_shape_test.cpp
  velocity_cone_test.cpp
  emitter_test.cpp
  death_burst_test.cpp
  pool_capacity_test.cpp)
target_link_libraries(plume_emitters_tests PRIVATE plume::engine_internals)
