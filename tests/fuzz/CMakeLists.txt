# libFuzzer harnesses of the file loaders (PLUME_BUILD_FUZZERS, Clang only; cmake/fuzz.sh
# builds and runs them). The libraries are instrumented through plume::options; only these
# executables link libFuzzer's main.
function(plume_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE plume::engine_internals)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # At the top of the build tree, where cmake/fuzz.sh runs them.
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

plume_fuzzer(plume_scene_loader_fuzz scene_loader_fuzz.cpp)
plume_fuzzer(plume_tableau_loader_fuzz tableau_loader_fuzz.cpp)
