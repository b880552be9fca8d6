plume_test_binary(plume_systems_tests
  particle_system_determinism_test.cpp
  particle_system_collision_test.cpp
  particle_system_collider_test.cpp
  particle_system_dynamics_test.cpp
  life_curve_test.cpp
  life_cycle_test.cpp
  spring_mesh_generators_test.cpp
  spring_implicit_euler_test.cpp
  spring_stability_test.cpp
  block_conjugate_gradient_test.cpp
  stability_search_test.cpp
  particle_implicit_euler_test.cpp
  numerical_guard_test.cpp
  particle_euler_test.cpp
  reference_problems_test.cpp
  accuracy_study_test.cpp)
target_link_libraries(plume_systems_tests PRIVATE plume::engine_internals plume::accuracy)
