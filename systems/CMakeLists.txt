target_sources(plume_engine PRIVATE
  attributes_over_life.cpp
  aggregation_multigrid.cpp
  block_conjugate_gradient.cpp
  block_sparse_matrix.cpp
  cloth.cpp
  fluid/sph_fluid.cpp
  jello.cpp
  mechanical_energy.cpp
  interaction_step.cpp
  numerical_guard.cpp
  particle_rest.cpp
  particle_system.cpp
  contact_log.cpp
  spring_implicit_euler.cpp
  spring_mesh.cpp
  stability_search.cpp)

if(plume_with_accuracy)
  add_subdirectory(reference)
endif()
