add_library(plume_systems
  attributes_over_life.cpp
  block_conjugate_gradient.cpp
  cloth.cpp
  jello.cpp
  mechanical_energy.cpp
  numerical_guard.cpp
  particle_system.cpp
  spring_implicit_euler.cpp
  spring_mesh.cpp
  stability_search.cpp
  reference/accuracy_method.cpp
  reference/accuracy_study.cpp
  reference/reference_problems.cpp)
add_library(plume::systems ALIAS plume_systems)
target_link_libraries(plume_systems PUBLIC plume::core)
# Boost.Odeint (header-only) runs the reference problems as Plume's peer.
target_link_libraries(plume_systems PRIVATE Boost::headers)
