#!/usr/bin/env bash
# Builds the `bench` target in Release and prints its figures (the ones in docs/benchmarks.md).
#
#   scripts/bench.sh [FILTER]
#
# FILTER is a Google Benchmark regular expression (e.g. Simulate, 'SimulateStreaming/1');
# default: every benchmark. Environment: BUILD_DIR (default build-bench), REPETITIONS (default 5;
# the median is the figure to quote).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-bench}"
filter="${1:-.}"
repetitions="${REPETITIONS:-5}"

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSWINGFREE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build_dir" --target bench -j2 >/dev/null

"$build_dir/bench/bench" --benchmark_filter="$filter" \
  --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true
