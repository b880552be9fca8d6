add_library(plume_core
  butcher_tableau.cpp
  particle_pool.cpp
  plane_collider.cpp
  pool_hash.cpp
  forces/spring_set.cpp)
add_library(plume::core ALIAS plume_core)
target_link_libraries(plume_core PUBLIC plume::options Eigen3::Eigen TBB::tbb)
