add_library(plume_systems
  particle_system.cpp
  spring_mesh.cpp
  cloth.cpp
  jello.cpp
  mechanical_energy.cpp
  spring_implicit_euler.cpp)
add_library(plume::systems ALIAS plume_systems)
target_link_libraries(plume_systems PUBLIC plume::core)
