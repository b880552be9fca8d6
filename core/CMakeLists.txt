target_sources(plume_engine PRIVATE
  butcher_tableau.cpp
  particle_pool.cpp
  plane_collider.cpp
  pool_hash.cpp
  forces/spring_set.cpp
  neighbours/neighbour_grid.cpp)
