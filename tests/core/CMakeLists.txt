plume_test_binary(plume_core_tests
  particle_pool_test.cpp
  integrator_order_test.cpp
  euler_stability_test.cpp
  integrator_stability_test.cpp
  column_algebra_test.cpp
  damped_spring_test.cpp
  spring_set_test.cpp
  plane_collider_test.cpp
  colliders/collider_grid_test.cpp
  colliders/contact_buffer_test.cpp
  colliders/collider_response_test.cpp
  colliders/collider_shapes_test.cpp
  colliders/level_set_test.cpp
  force_field_test.cpp
  random_test.cpp
  curl_noise_test.cpp
  buoyancy_test.cpp
  algebra_combinations_test.cpp
  butcher_tableau_test.cpp
  explicit_runge_kutta_test.cpp
  adaptive_runge_kutta_test.cpp
  implicit_euler_test.cpp
  bdf2_test.cpp
  neighbour_grid_test.cpp
  pass_team_test.cpp
  allocation_counter.cpp)
# The reference problems the solvers are measured on are the accuracy study's.
target_link_libraries(plume_core_tests PRIVATE plume::engine_internals plume::accuracy)
# allocation_counter.cpp counts the binary's mallocs (Eigen's allocations among them).
target_link_options(plume_core_tests PRIVATE "LINKER:--wrap=malloc")
