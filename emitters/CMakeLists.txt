target_sources(plume_engine PRIVATE
  death_burst.cpp
  emitter.cpp
  impact_burst.cpp
  pool_capacity.cpp
  rain_block.cpp
  spawn_shape.cpp
  velocity_cone.cpp)
