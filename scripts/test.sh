#!/usr/bin/env bash
# Builds everything and runs every test, in three stages that each say when they start and how
# long they took:
#   1. release     ./build (Release): unit, CLI, HTTP integration and load tests through CTest
#   2. sanitizers  ./build-asan (ASan+UBSan) and ./build-tsan (TSan): scripts/test_sanitizers.sh
#   3. fuzz        every libFuzzer target for FUZZ_SECONDS (default 30) each: scripts/fuzz.sh
# SWINGFREE_TEST_STAGES picks stages, e.g. "release" or "sanitizers fuzz" (default all three).
set -euo pipefail
cd "$(dirname "$0")/.."
stages=${SWINGFREE_TEST_STAGES:-release sanitizers fuzz}

run_stage() {
  local name=$1 start=$SECONDS
  shift
  echo "=== stage $name"
  "$@"
  echo "=== stage $name passed in $((SECONDS - start)) s"
}

release() {
  bash scripts/build.sh
  (cd build && ctest --output-on-failure -j"$(nproc)" --timeout 600)
}

for stage in $stages; do
  case "$stage" in
    release) run_stage release release ;;
    sanitizers) run_stage sanitizers bash scripts/test_sanitizers.sh ;;
    fuzz) run_stage fuzz bash scripts/fuzz.sh build-asan "${FUZZ_SECONDS:-30}" ;;
    *) echo "unknown stage '$stage' (release, sanitizers, fuzz)" >&2; exit 2 ;;
  esac
done
