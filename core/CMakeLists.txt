target_sources(plume_engine PRIVATE
  butcher_tableau.cpp
  colliders/collider.cpp
  colliders/collider_contact.cpp
  colliders/collider_grid.cpp
  colliders/collider_set.cpp
  colliders/contact_buffer.cpp
  colliders/height_field.cpp
  colliders/level_set.cpp
  colliders/solid_box.cpp
  colliders/solid_capsule.cpp
  colliders/solid_sphere.cpp
  particle_pool.cpp
  plane_collider.cpp
  pool_hash.cpp
  forces/spring_set.cpp
  neighbours/neighbour_grid.cpp)
