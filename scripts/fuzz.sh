#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for SECONDS each (default 30), two at a time, starting
# from its seed corpus (tests/fuzz/corpus/<target>/) and the inputs of past findings
# (tests/fuzz/regressions/<target>/). A crash, leak, sanitizer report or timeout fails the run;
# the input that caused it is kept in BUILD_DIR/fuzz-findings/ — add it to
# tests/fuzz/regressions/<target>/ once fixed, so CTest replays it (fuzz_replay.<target>).
# usage: scripts/fuzz.sh [BUILD_DIR] [SECONDS]   (BUILD_DIR from scripts/test_sanitizers.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build-asan}
SECONDS_EACH=${2:-30}
FUZZ_DIR="$BUILD_DIR/tests/fuzz"
FINDINGS="$BUILD_DIR/fuzz-findings"
targets=$(cd tests/fuzz && ls ./*_fuzz.cpp | sed 's|^\./||; s|\.cpp$||')
mkdir -p "$FINDINGS"

run_target() {
  local target=$1 name=${1%_fuzz}
  local corpus="$BUILD_DIR/fuzz-corpus/$name" log="$FINDINGS/$name.log"
  mkdir -p "$corpus" "$FINDINGS/$name"
  # New inputs go to the build folder's corpus; the seeds in the tree stay as committed.
  local start=$SECONDS
  if "$FUZZ_DIR/$target" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="$FINDINGS/$name/" \
       "$corpus" "tests/fuzz/corpus/$name" $(ls -d "tests/fuzz/regressions/$name" 2>/dev/null) \
       > "$log" 2>&1; then
    echo "fuzz $name: ok, $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') runs in $((SECONDS - start)) s, corpus $(ls "$corpus" | wc -l) inputs"
  else
    echo "fuzz $name: FAILED after $((SECONDS - start)) s; input in $FINDINGS/$name/" >&2
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$log" | head -10 >&2
    return 1
  fi
}
export -f run_target
export BUILD_DIR SECONDS_EACH FUZZ_DIR FINDINGS

# Two at a time: CI has two cores.
echo "$targets" | xargs -P 2 -I{} bash -c 'run_target {}'
