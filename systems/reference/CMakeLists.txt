# The accuracy study: reference problems with exact solutions, each integrator measured on
# them, Boost.Odeint (header-only) run beside as Plume's peer. A library of its own for the
# CLI's `plume accuracy`, the tests and the benchmarks; no part of Plume::engine, so a game
# never builds or links it.
add_library(plume_accuracy STATIC
  accuracy_method.cpp
  accuracy_study.cpp
  reference_problems.cpp)
add_library(plume::accuracy ALIAS plume_accuracy)
target_link_libraries(plume_accuracy PUBLIC plume::engine_internals PRIVATE Boost::headers)
