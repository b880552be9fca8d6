# Compiler settings every Plume target shares through plume::options.
add_library(plume_options INTERFACE)
add_library(plume::options ALIAS plume_options)
target_compile_options(plume_options INTERFACE
  -Wall -Wextra -pedantic
  # Keep a*b+c as two rounded operations everywhere, so results do not change with the
  # compiler's choice to fuse them: part of Plume's bit-identical-state promise.
  -ffp-contract=off
  # Plume never reads floating-point exception flags or errno after maths calls. Saying so
  # lets the compiler evaluate both sides of a select and use the sqrt instruction, which is
  # what vectorises the branch-free kernels (collisions, fields). Unlike -ffast-math this
  # changes no result: every operation is still IEEE-rounded and in source order.
  -fno-trapping-math -fno-math-errno)
target_include_directories(plume_options INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
include(cmake/X86Level.cmake)

set(plume_sanitizer_builds 0)
foreach(option PLUME_SANITIZE_ADDRESS PLUME_SANITIZE_THREAD PLUME_BUILD_FUZZERS)
  if(${option})
    math(EXPR plume_sanitizer_builds "${plume_sanitizer_builds} + 1")
  endif()
endforeach()
if(plume_sanitizer_builds GREATER 1)
  message(FATAL_ERROR "PLUME_SANITIZE_ADDRESS, PLUME_SANITIZE_THREAD and PLUME_BUILD_FUZZERS exclude each other")
endif()
# Undefined behaviour stops the program at the first report (-fno-sanitize-recover), so a
# test or a fuzzer fails on it instead of printing a warning nobody reads.
if(PLUME_SANITIZE_ADDRESS)
  target_compile_options(plume_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(plume_options INTERFACE -fsanitize=address,undefined)
endif()
# Fuzzers: every library is instrumented for libFuzzer's coverage and checked by ASan and
# UBSan (but for the third-party checks cmake/ubsan_ignore.txt lists); only the fuzz
# targets themselves link libFuzzer's main (tests/fuzz/). cmake/sanitize.sh address runs
# the test suite in such a build too.
if(PLUME_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PLUME_BUILD_FUZZERS needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(plume_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
    -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/cmake/ubsan_ignore.txt)
  target_link_options(plume_options INTERFACE -fsanitize=address,undefined)
endif()
if(PLUME_SANITIZE_THREAD)
  target_compile_options(plume_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(plume_options INTERFACE -fsanitize=thread)
endif()
