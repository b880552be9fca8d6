cmake_minimum_required(VERSION 3.25)
project(Plume VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Data-oriented, multithreaded particle effects engine")

# Release unless told otherwise; as a subproject, the parent's choice stands.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PLUME_SANITIZE_ADDRESS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLUME_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
# A project that adds Plume with add_subdirectory gets the engine (Plume::engine) and only
# what it asks for besides, so it needs none of the renderer's, the accuracy study's or the
# test tools' dependencies.
option(PLUME_BUILD_RENDER "Build the clip renderer, Plume::render (OSMesa, libpng)" ${PROJECT_IS_TOP_LEVEL})
option(PLUME_BUILD_CLI "Build the plume program" ${PROJECT_IS_TOP_LEVEL})
option(PLUME_BUILD_EXAMPLES "Build the example programs (plume_game_loop)" ${PROJECT_IS_TOP_LEVEL})
option(PLUME_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(PLUME_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ${PROJECT_IS_TOP_LEVEL})
option(PLUME_BUILD_FUZZERS "Build the libFuzzer harnesses of the file loaders (Clang only)" OFF)
option(PLUME_INSTALL "Generate the install rules of the Plume package" ${PROJECT_IS_TOP_LEVEL})

# What a chosen part needs is built with it: the tests run the CLI; the CLI, the tests and
# the benchmarks use the renderer and the accuracy study; W5 measures the example game loop.
set(plume_with_cli ${PLUME_BUILD_CLI})
if(PLUME_BUILD_TESTS)
  set(plume_with_cli ON)
endif()
set(plume_with_render ${PLUME_BUILD_RENDER})
set(plume_with_accuracy OFF)
if(plume_with_cli OR PLUME_BUILD_BENCHMARKS)
  set(plume_with_render ON)
  set(plume_with_accuracy ON)
endif()
set(plume_with_examples ${PLUME_BUILD_EXAMPLES})
if(PLUME_BUILD_BENCHMARKS)
  set(plume_with_examples ON)
endif()

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/CompilerOptions.cmake)

# Plume::engine, the simulation, is one static library: core/, systems/, emitters/ and the
# simulation parts of effects/ each add their sources to it (target_sources), so every
# source compiles once, a game links one archive, and the package exports one target.
# Its interface is the public headers (include/plume/) and oneTBB, which they name
# (tbb::task_arena); Eigen and nlohmann_json are header-only and private, needed to build
# Plume but never by its users; libpng and OpenVDB are private too, but a static library's
# users link them (PlumeConfig.cmake finds them).
add_library(plume_engine STATIC)
add_library(Plume::engine ALIAS plume_engine)
set_target_properties(plume_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(plume_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(plume_engine
  PUBLIC TBB::tbb
  PRIVATE $<BUILD_INTERFACE:plume::options> $<BUILD_INTERFACE:Eigen3::Eigen>
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> PNG::PNG OpenVDB::openvdb)

# The engine from inside: its internal headers ("core/...", "effects/...") and their
# dependencies, for Plume's own renderer, accuracy study, programs, tests and benchmarks.
add_library(plume_engine_internals INTERFACE)
add_library(plume::engine_internals ALIAS plume_engine_internals)
target_link_libraries(plume_engine_internals INTERFACE
  plume_engine plume::options Eigen3::Eigen nlohmann_json::nlohmann_json)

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
if(PLUME_INSTALL)
  include(cmake/Install.cmake)
endif()
