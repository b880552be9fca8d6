add_library(plume_emitters
  death_burst.cpp
  emitter.cpp
  pool_capacity.cpp
  rain_block.cpp
  spawn_shape.cpp
  velocity_cone.cpp)
add_library(plume::emitters ALIAS plume_emitters)
target_link_libraries(plume_emitters PUBLIC plume::systems)
