# Particle caches: frames of an effect's particles in the formats other tools open
# (OpenVDB points for Houdini, binary PLY for Blender, VTK XML for ParaView). Internal: the
# plume program writes them; OpenVDB stays private to this library.
add_library(plume_cache STATIC
  cache_frame.cpp
  ply_cache.cpp
  vdb_cache.cpp
  vtk_cache.cpp)
add_library(plume::cache ALIAS plume_cache)
target_link_libraries(plume_cache PUBLIC plume_engine PRIVATE plume::engine_internals OpenVDB::openvdb)
