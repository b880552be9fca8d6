# Plume::render, clips: the OSMesa renderer, PNG frames and contact sheets, the pipe to the
# ffmpeg program (found on PATH when a video is asked for, so not a build dependency).
# OSMesa and libpng stay private: only a program that links Plume::render links them.
add_library(plume_render STATIC
  clip_renderer.cpp
  contact_sheet.cpp
  depth_sort.cpp
  frame_pipeline.cpp
  gl_context.cpp
  gl_program.cpp
  gl_target.cpp
  hdr_frame.cpp
  motion_blur.cpp
  png_file.cpp
  program_on_path.cpp
  renderer.cpp
  shadow_grid.cpp
  sprite_textures.cpp
  spring_surface.cpp
  sprite_looks.cpp
  trail_history.cpp
  trail_ribbons.cpp
  video_encoder.cpp
  view_transform.cpp)
add_library(Plume::render ALIAS plume_render)
set_target_properties(plume_render PROPERTIES EXPORT_NAME render)
target_link_libraries(plume_render
  PUBLIC plume_engine
  PRIVATE $<BUILD_INTERFACE:plume::engine_internals> OSMesa::OSMesa PNG::PNG)
