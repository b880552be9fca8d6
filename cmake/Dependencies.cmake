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

if(PLUME_BUILD_TESTS)
  plume_require(GTest)
endif()
if(PLUME_BUILD_BENCHMARKS)
  plume_require(benchmark)
endif()
