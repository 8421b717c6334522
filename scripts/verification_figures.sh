#!/usr/bin/env bash
# The figures of docs/verification.md: builds the simulation tests, runs the physics suites and
# prints what each test measured (the lines the tests print), under the test's name. Fails when a
# test fails. The test binary is the one CTest runs for these suites, found through CTest.
# Usage: scripts/verification_figures.sh [build-dir]
set -euo pipefail
build=${1:-build}
suites='FreePendulum ConstraintReference Servo Integrator LinearModel'
filter=$(printf '%s.*:' $suites)

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$(dirname "$0")/.." -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
fi
# The binary that holds the first suite: build it once so that CTest knows its tests.
binary_of() {
  ctest --test-dir "$build" --show-only=json-v1 -R "^$1\\." |
    jq -r '[.tests[].command[0]] | first // empty'
}
binary=$(binary_of FreePendulum)
if [[ -z "$binary" ]]; then
  cmake --build "$build" -j2 > /dev/null
  binary=$(binary_of FreePendulum)
fi
cmake --build "$build" -j2 --target "$(basename "$binary")" > /dev/null

echo "# $(basename "$binary") --gtest_filter=${filter%:}"
"$binary" --gtest_filter="${filter%:}" --gtest_color=no | awk '
  /^\[ RUN      \]/ { name = $4; next }
  /^\[/ || /^Running main\(\)/ || /^Note: Google Test filter/ || !NF { next }
  name != "" { print ""; print "## " name; name = "" }
  { print }'
