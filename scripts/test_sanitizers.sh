#!/usr/bin/env bash
# The sanitizer stage of scripts/test.sh, in two extra build folders (clang, -O1):
#   build-asan  AddressSanitizer + UndefinedBehaviorSanitizer (+ libFuzzer coverage): the unit
#               tests, the HTTP integration tests against the instrumented server, and a replay
#               of every fuzz target's seeds and past findings (scripts/fuzz.sh fuzzes them).
#   build-tsan  ThreadSanitizer: the job service, storage and live-session concurrency tests.
# Only the targets those tests need are built. A sanitizer report aborts the process, so the test
# that caused it fails.
# usage: scripts/test_sanitizers.sh [asan|tsan]   (default both)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# configure DIR CXX_FLAGS CMAKE_OPTIONS...
configure() {
  CC=clang CXX=clang++ cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="$2" -DSWINGFREE_BUILD_BENCHMARKS=OFF "${@:3}" > /dev/null
}
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1

if [[ "${1:-asan}" == asan || -z "${1:-}" ]]; then
  echo "== sanitizers: ASan + UBSan (build-asan)"
  # Assertions stay on here: a broken precondition is a finding too.
  configure build-asan "-O1 -gline-tables-only" -DSWINGFREE_SANITIZE=address,undefined \
    -DSWINGFREE_BUILD_FUZZERS=ON
  cmake --build build-asan -j"$jobs" --target sim_tests plan_tests api_tests storage_tests \
    server_tests swingfree-server swingfree fuzzers
  echo "== sanitizers: build-asan built after $SECONDS s"
  # The unit tests of the code that reads outside input or shares state (sim, api, storage,
  # server) and of the optimizer, the HTTP integration scenarios and the fuzz replays. Not here:
  # the load tests (their latency bounds are for the optimized build), the Slurm, browser,
  # deployment and CLI checks, the long optimizer scenarios and the two that wait longest on
  # simulated jobs (kill9_mid_job, single_flight: 111 s and 66 s instrumented), the diagnosis'
  # own test suite (diagnose_tests), sim_tests' slow reference integrations and the plan tests
  # that run whole optimizations over and over (below: 1.7-12.5 s each in Release, 44 s of the
  # suite's 48; instrumented up to 27 times that). The Release stage runs them all.
  build-asan/tests/unit/sim/sim_tests --gtest_brief=1 --gtest_filter='-ConstraintReference.*'
  build-asan/tests/unit/plan/plan_tests --gtest_brief=1 --gtest_filter='-PaperExperiment.*:Robust.*:MinTime.BangCoastBangMoreChains*:Solver.SameRequestSameResultBits:Solver.ReportsItsAlgorithmsAndCommands:Workspace.EveryCase*:Workspace.ALargerBound*:Workspace.ABoundBelow*'
  build-asan/tests/unit/api/api_tests --gtest_brief=1
  build-asan/tests/unit/storage/storage_tests --gtest_brief=1
  build-asan/tests/integration/server_tests --gtest_brief=1
  (cd build-asan && ctest -j"$jobs" --output-on-failure --timeout 600 -L 'integration|fuzz' \
    -LE slurm -E 'integration\.(optimizer_end_to_end|precompute_resume|min_time_feasibility|diagnosis_job|kill9_mid_job|single_flight)')
  echo "== sanitizers: ASan tests done after $SECONDS s"
fi

if [[ "${1:-tsan}" == tsan || -z "${1:-}" ]]; then
  echo "== sanitizers: TSan (build-tsan)"
  configure build-tsan "-O1 -gline-tables-only -DNDEBUG" -DSWINGFREE_SANITIZE=thread
  cmake --build build-tsan -j"$jobs" --target storage_tests server_tests
  echo "== sanitizers: build-tsan built after $SECONDS s"
  build-tsan/tests/unit/storage/storage_tests --gtest_brief=1
  build-tsan/tests/integration/server_tests --gtest_brief=1 \
    --gtest_filter='JobService*:SessionStoreConcurrency*'
  echo "== sanitizers: TSan tests done after $SECONDS s"
fi
