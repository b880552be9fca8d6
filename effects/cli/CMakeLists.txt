# The plume program, built at the top of the build tree (build/plume) where scripts and
# the end-to-end tests expect it.
add_executable(plume
  main.cpp
  accuracy_arguments.cpp
  accuracy_command.cpp
  accuracy_report.cpp
  arguments.cpp
  atomic_output_file.cpp
  cached_frames.cpp
  check_command.cpp
  checkpoint_output.cpp
  csv_dump.cpp
  effects_command.cpp
  frame_range.cpp
  option_values.cpp
  particle_cache_writer.cpp
  render_arguments.cpp
  render_command.cpp
  render_progress.cpp
  run_owner.cpp
  simulate_command.cpp
  simulation_fault.cpp
  staging_folder.cpp
  stop_request.cpp
  stability_report.cpp
  usage.cpp
  work_precision_plot.cpp)
target_link_libraries(plume PRIVATE Plume::render plume::accuracy plume::cache plume::checkpoint plume::engine_internals)
target_compile_definitions(plume PRIVATE PLUME_VERSION="${PROJECT_VERSION}")
set_target_properties(plume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
