# One GoogleTest binary per source folder, each test registered with CTest.
include(GoogleTest)

add_library(plume_test_main STATIC test_main.cpp)
target_link_libraries(plume_test_main PUBLIC GTest::gtest plume::options)

function(plume_test_binary name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE plume_test_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

add_subdirectory(core)
add_subdirectory(systems)
add_subdirectory(emitters)
add_subdirectory(effects)
