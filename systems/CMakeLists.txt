add_library(plume_systems
  particle_system.cpp)
add_library(plume::systems ALIAS plume_systems)
target_link_libraries(plume_systems PUBLIC plume::core)
