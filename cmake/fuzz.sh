#!/usr/bin/env bash
# Fuzzes the scene and tableau loaders for a bounded time each:
#   cmake/fuzz.sh [SECONDS]      (default 60 per fuzzer)
# The libFuzzer harnesses of tests/fuzz/ are those of the ASan + UBSan build, made with Clang
# by `cmake/sanitize.sh address` in build-asan/ (or $PLUME_SANITIZE_BUILD_DIR), which this
# brings up to date first (nothing to do after that stage). Each is seeded from a scratch
# copy of its corpus (every example scene; tests/fuzz/tableau_seeds/), so the repository
# stays clean, and fails on any crash, leak, timeout or out-of-memory. A failing input is
# kept as <build>/<fuzzer>-artifacts/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
build=${PLUME_SANITIZE_BUILD_DIR:-$root/build-asan}

PLUME_SANITIZE_BUILD_DIR="$build" "$root/cmake/sanitize.sh" address build

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
run_fuzzer() {
  local name=$1 seeds=$2
  local corpus=$build/$name-corpus artifacts=$build/$name-artifacts
  rm -rf "$corpus" "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  cp "$seeds"/*.json "$corpus"/
  echo "fuzz: $name for $seconds s"
  # -timeout: one input may take 10 s at most; -rss_limit_mb: 2 GiB in all;
  # -malloc_limit_mb: no single allocation beyond 1 GiB (an absurd count must be refused,
  # not allocated); a fixed -seed makes a run repeatable.
  local status=0
  "$build/$name" "$corpus" -dict="$root/tests/fuzz/json.dict" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -seed=1 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" >"$build/$name.log" 2>&1 || status=$?
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY|==[0-9]+==ERROR)|Done [0-9]+ runs' "$build/$name.log" || true
  # libFuzzer exits non-zero on a crash, leak, timeout or OOM, and leaves the input.
  if [ "$status" -ne 0 ] || [ -n "$(ls -A "$artifacts")" ]; then
    echo "fuzz: $name failed (exit $status); input in $artifacts, log in $build/$name.log" >&2
    tail -n 40 "$build/$name.log" >&2
    return 1
  fi
}
run_fuzzer plume_scene_loader_fuzz "$root/scenes"
run_fuzzer plume_tableau_loader_fuzz "$root/tests/fuzz/tableau_seeds"
