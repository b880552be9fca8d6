# Checkpoints: a World's whole state between steps, saved to resume it bit for bit.
# Internal: the plume program and Plume's tests use it.
add_library(plume_checkpoint STATIC
  byte_stream.cpp
  checkpoint.cpp
  checkpoint_file.cpp
  collider_poses.cpp
  effect_state.cpp
  pool_state.cpp
  scene_fingerprint.cpp
  world_state.cpp)
add_library(plume::checkpoint ALIAS plume_checkpoint)
target_link_libraries(plume_checkpoint PUBLIC plume_engine PRIVATE plume::engine_internals)
