# A game's build, in miniature: a project of its own that uses Plume as a package, the way
# README.md's "Using Plume in a game" says. tests/consumer/check.sh (a stage of .ci/run)
# builds it against a fresh install of build/:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=<Plume's install prefix>
# With -DPLUME_SOURCE_DIR=<Plume's sources> it builds Plume itself as a subproject instead,
# which must then give the same program from the engine alone.
cmake_minimum_required(VERSION 3.25)
project(PlumeConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(PLUME_SOURCE_DIR "" CACHE PATH "Plume's sources, to build it here instead of finding it installed")
if(PLUME_SOURCE_DIR)
  add_subdirectory(${PLUME_SOURCE_DIR} plume)
else()
  find_package(Plume 0.2 REQUIRED COMPONENTS render)
endif()

add_executable(plume_consumer main.cpp)
target_compile_options(plume_consumer PRIVATE -Wall -Wextra -pedantic)
# The engine alone: no renderer, so no OSMesa in the program.
target_link_libraries(plume_consumer PRIVATE Plume::engine)

# Clips: Plume::render, as a tool that makes them links it.
if(TARGET Plume::render)
  add_executable(plume_consumer_clip clip.cpp)
  target_compile_options(plume_consumer_clip PRIVATE -Wall -Wextra -pedantic)
  target_link_libraries(plume_consumer_clip PRIVATE Plume::render)
endif()
