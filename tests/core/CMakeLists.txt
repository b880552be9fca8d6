plume_test_binary(plume_core_tests
  particle_pool_test.cpp
  integrator_order_test.cpp
  euler_stability_test.cpp
  column_algebra_test.cpp
  damped_spring_test.cpp
  spring_set_test.cpp
  plane_collider_test.cpp
  force_field_test.cpp
  random_test.cpp)
# The reference problems the solvers are measured on live in systems/.
target_link_libraries(plume_core_tests PRIVATE plume::systems)
