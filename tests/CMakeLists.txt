# One GoogleTest binary per source folder, each test registered with CTest.
include(GoogleTest)

# Floating-point traps stay off: Plume is built with -fno-trapping-math, so vectorised
# loops may compute discarded lanes (a padded 1/0) that a trap would report falsely.
# Tests check finiteness where it matters instead.
function(plume_test_binary name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main plume::options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

add_subdirectory(core)
add_subdirectory(systems)
add_subdirectory(emitters)
add_subdirectory(effects)
