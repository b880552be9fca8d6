#!/usr/bin/env bash
# Builds the test suite with a sanitizer in a build folder of its own and runs it:
#   cmake/sanitize.sh address   AddressSanitizer + UndefinedBehaviorSanitizer, every test but
#                               three long stiff-spring simulations; the loaders' fuzzers
#                               are built with it (cmake/fuzz.sh runs them)
#   cmake/sanitize.sh thread    ThreadSanitizer, the tests that step pools on many threads
#   cmake/sanitize.sh MODE build   builds only
# The build goes to build-asan/ or build-tsan/ (or $PLUME_SANITIZE_BUILD_DIR). Any report
# fails the run: UBSan and TSan halt at the first one, ASan always does.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${PLUME_JOBS:-$(nproc)}

if [ -n "${2:-}" ] && [ "$2" != build ]; then
  echo "usage: cmake/sanitize.sh address|thread [build]" >&2
  exit 2
fi
case "${1:-}" in
  address)
    build=${PLUME_SANITIZE_BUILD_DIR:-$root/build-asan}
    # With Clang, and every library instrumented for libFuzzer's coverage as well as checked
    # by ASan and UBSan (PLUME_BUILD_FUZZERS), so that the suite and the loaders' fuzzers are
    # built from the same objects: one sanitizer build serves this stage and cmake/fuzz.sh.
    option=PLUME_BUILD_FUZZERS
    compiler=${PLUME_SANITIZE_CXX:-$(command -v clang++ || command -v clang++-14)}
    targets=(plume_core_tests plume_systems_tests plume_emitters_tests plume_effects_tests plume_world_tests
             plume_scene_loader_fuzz plume_tableau_loader_fuzz)
    # Leaks are errors too, except those made inside Mesa's OSMesa, which the renderer
    # tests draw with and which keeps some records until exit (cmake/lsan.supp).
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1}
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/cmake/lsan.supp:print_suppressions=0}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    extra_options=(-DCMAKE_CXX_COMPILER="$compiler" -DPLUME_TEST_SELECTION= -DPLUME_TEST_EXCLUSION=)
    # Every test but three that simulate seconds of stiff cloth and jello under implicit
    # Euler (4 minutes of the stage's CPU under ASan): the same solver, spring and plane
    # code runs in the shorter cloth and jello tests (Determinism, StepAllocation,
    # WorldCheckpoint, SpringBdf2), and the tests stage runs all three.
    ctest_selection=(-E 'StiffCloth\.ImplicitEulerHangsStably|Jello\.DroppedFromTwoMetres|FarFromOrigin\.')
    ;;
  thread)
    build=${PLUME_SANITIZE_BUILD_DIR:-$root/build-tsan}
    option=PLUME_SANITIZE_THREAD
    targets=(plume_core_tests plume_systems_tests plume_effects_tests plume_world_tests)
    # Against a oneTBB built with TSan (cmake/tsan_tbb.sh), so that TSan sees TBB's own
    # hand-overs between threads.
    "$root/cmake/tsan_tbb.sh" "$build/onetbb-tsan"
    extra_options=(-DTBB_DIR="$build/onetbb-tsan/install/lib/cmake/TBB")
    export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
    # The tests that run pools, springs, sorts and worlds on several threads: determinism
    # over thread counts, the parallel algebra and the World. The end-to-end CLI tests are
    # left out (they spawn the plume program, whose own threads are the same code paths as
    # the World tests, ten times slower under TSan), and so is every test that draws
    # (Renderer, LitSmoke: Mesa's llvmpipe threads are not instrumented, so TSan cannot see
    # their synchronisation; the shadow grid's own thread-count test, ShadowGrid, stays in).
    # The build compiles only the test files that hold a selected test (tests/CMakeLists.txt).
    selection='ThreadCount|Threads|Parallel|Determinism|EffectsWorld\.|WorldAdvance\.|DepthSort\.'
    exclusion='Cli\.|PlumeCommands\.|Renderer\.|LitSmoke\.'
    extra_options+=(-DPLUME_TEST_SELECTION="$selection" -DPLUME_TEST_EXCLUSION="$exclusion")
    ctest_selection=(-R "$selection" -E "$exclusion")
    ;;
  *)
    echo "usage: cmake/sanitize.sh address|thread [build]" >&2
    exit 2
    ;;
esac

# -O1 -g1: a sanitizer report needs line tables only, and against -O2 -g this takes about
# half the compile time on the template-heavy sources (OpenVDB's, Eigen's), which is most
# of this stage; the tests themselves run a little slower.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -D$option=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DPLUME_BUILD_BENCHMARKS=OFF -DPLUME_BUILD_EXAMPLES=OFF -DPLUME_BUILD_TESTS=ON "${extra_options[@]}" >/dev/null
cmake --build "$build" -j"$jobs" --target "${targets[@]}"
[ "${2:-}" = build ] && exit 0
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 600 "${ctest_selection[@]}"
