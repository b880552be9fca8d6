cmake_minimum_required(VERSION 3.25)
project(Plume VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Data-oriented, multithreaded particle effects engine")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PLUME_SANITIZE_ADDRESS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLUME_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(PLUME_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(PLUME_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ${PROJECT_IS_TOP_LEVEL})
option(PLUME_BUILD_FUZZERS "Build the libFuzzer harnesses of the file loaders (Clang only)" OFF)

include(cmake/Dependencies.cmake)
include(cmake/CompilerOptions.cmake)

add_subdirectory(core)
add_subdirectory(systems)
add_subdirectory(emitters)
add_subdirectory(effects)

if(PLUME_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(PLUME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLUME_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
