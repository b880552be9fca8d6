# Every external dependency Plume uses, found in one place, and only those of the parts
# being built (see plume_with_* in CMakeLists.txt). They come from the Debian packages
# listed in cmake/debian-packages.txt; cmake/setup.sh installs them.
function(plume_require package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "Plume needs ${package}: install the Debian packages of "
                        "cmake/debian-packages.txt (cmake/setup.sh does it).")
  endif()
endfunction()

# The engine.
plume_require(Eigen3 3.4 NO_MODULE)
plume_require(TBB)
plume_require(nlohmann_json 3.10)
# Height-field colliders read grey PNGs.
plume_require(PNG 1.6)

if(plume_with_render)
  list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)  # FindOSMesa.cmake
  plume_require(OSMesa)
endif()
# Header-only: Odeint, the peer of the accuracy study and of the W1 benchmarks (which
# come with the study).
if(plume_with_accuracy)
  plume_require(Boost 1.74 CONFIG)
endif()
# OpenVDB, for the particle caches the program writes (its CMake module ships in Debian's
# libopenvdb-dev, beside the library).
if(plume_with_cli)
  list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
  plume_require(OpenVDB)
endif()
if(PLUME_BUILD_TESTS)
  plume_require(GTest)
endif()
if(PLUME_BUILD_BENCHMARKS)
  plume_require(benchmark)
endif()
