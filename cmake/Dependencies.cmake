# Every external dependency Plume uses, found in one place. They come from the Debian
# packages listed in cmake/debian-packages.txt; cmake/setup.sh installs them.
function(plume_require package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "Plume needs ${package}: install the Debian packages of "
                        "cmake/debian-packages.txt (cmake/setup.sh does it).")
  endif()
endfunction()

plume_require(Eigen3 3.4 NO_MODULE)
plume_require(TBB)
plume_require(nlohmann_json 3.10)
plume_require(Boost 1.74 CONFIG)  # header-only: Odeint, the accuracy study's peer
find_package(Threads REQUIRED)
plume_require(PNG 1.6)
# OSMesa ships no CMake package: its header and library, as one imported target.
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
if(NOT OSMESA_INCLUDE_DIR OR NOT OSMESA_LIBRARY)
  message(FATAL_ERROR "Plume needs OSMesa: install the Debian packages of "
                      "cmake/debian-packages.txt (cmake/setup.sh does it).")
endif()
add_library(plume_osmesa INTERFACE IMPORTED)
target_include_directories(plume_osmesa INTERFACE ${OSMESA_INCLUDE_DIR})
target_link_libraries(plume_osmesa INTERFACE ${OSMESA_LIBRARY})

if(PLUME_BUILD_TESTS)
  plume_require(GTest)
endif()
if(PLUME_BUILD_BENCHMARKS)
  plume_require(benchmark)
endif()
