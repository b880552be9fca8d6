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
# OpenVDB: the engine reads signed-distance colliders from level sets, the program writes
# particle caches. Its CMake module ships in Debian's libopenvdb-dev, beside the library;
# the installed package's config looks for it there too (PlumeConfig.cmake.in).
set(PLUME_OPENVDB_MODULE_DIR /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
list(APPEND CMAKE_MODULE_PATH ${PLUME_OPENVDB_MODULE_DIR})
plume_require(OpenVDB)
if(PLUME_BUILD_TESTS)
  plume_require(GTest)
endif()
if(PLUME_BUILD_BENCHMARKS)
  plume_require(benchmark)
endif()
