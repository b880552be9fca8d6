# One GoogleTest binary per source folder, each test registered with CTest.
include(GoogleTest)

# Floating-point traps stay off: Plume is built with -fno-trapping-math, so vectorised
# loops may compute discarded lanes (a padded 1/0) that a trap would report falsely.
# Tests check finiteness where it matters instead.
#
# A build can run a subset of the suite: PLUME_TEST_SELECTION and PLUME_TEST_EXCLUSION are
# the regular expressions of ctest -R and -E over test names (cmake/sanitize.sh thread sets
# them). Such a build compiles only the test files with a test the selection keeps, and
# every file that defines no test (support code). A test is judged by "Suite.Name"; a
# parameterised one also by "Prefix/Suite." of each instantiation, but not by its
# parameters' names.
set(PLUME_TEST_SELECTION "" CACHE STRING "Build only the test files holding a test whose name this matches")
set(PLUME_TEST_EXCLUSION "" CACHE STRING "... and not this")

function(plume_selected_sources out)
  set(kept)
  set(space "[ \t\r\n]*")
  foreach(source IN LISTS ARGN)
    file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${source} text)
    string(REGEX MATCHALL "\nTEST(_F|_P)?\\(${space}[A-Za-z0-9_]+,${space}[A-Za-z0-9_]+" tests "${text}")
    string(REGEX MATCHALL "INSTANTIATE_TEST_SUITE_P\\(${space}[A-Za-z0-9_]+,${space}[A-Za-z0-9_]+" instances "${text}")
    set(names)
    foreach(test IN LISTS tests)
      string(REGEX REPLACE ".*\\(${space}([A-Za-z0-9_]+),${space}([A-Za-z0-9_]+)" "\\1.\\2" name "${test}")
      list(APPEND names ${name})
    endforeach()
    foreach(instance IN LISTS instances)
      string(REGEX REPLACE ".*\\(${space}([A-Za-z0-9_]+),${space}([A-Za-z0-9_]+)" "\\1/\\2." name "${instance}")
      list(APPEND names ${name})
    endforeach()
    set(keep FALSE)
    if(NOT tests)
      set(keep TRUE)
    endif()
    foreach(name IN LISTS names)
      if(name MATCHES "${PLUME_TEST_SELECTION}" AND
         (PLUME_TEST_EXCLUSION STREQUAL "" OR NOT name MATCHES "${PLUME_TEST_EXCLUSION}"))
        set(keep TRUE)
      endif()
    endforeach()
    if(keep)
      list(APPEND kept ${source})
    endif()
  endforeach()
  set(${out} ${kept} PARENT_SCOPE)
endfunction()

function(plume_test_binary name)
  set(sources ${ARGN})
  if(PLUME_TEST_SELECTION)
    plume_selected_sources(sources ${ARGN})
  endif()
  if(NOT sources)
    # None of its tests is selected: the binary is left out of the build.
    add_executable(${name} EXCLUDE_FROM_ALL ${ARGN})
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE GTest::gtest_main plume::options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

# The end-to-end tests run the built program on the example scenes: a binary with a file
# that includes tests/effects/plume_program.hpp waits for the program and is told where it
# and the scenes are.
function(plume_tests_run_the_program name)
  target_compile_definitions(${name} PRIVATE
    PLUME_EXECUTABLE="$<TARGET_FILE:plume>"
    PLUME_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  get_target_property(sources ${name} SOURCES)
  foreach(source IN LISTS sources)
    file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${source} runs REGEX "plume_program\\.hpp")
    if(runs)
      add_dependencies(${name} plume)
      return()
    endif()
  endforeach()
endfunction()

add_subdirectory(core)
add_subdirectory(systems)
add_subdirectory(emitters)
add_subdirectory(effects)
