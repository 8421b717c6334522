#!/usr/bin/env bash
# Builds `workspace_sweep` in Release and prints the min_time workspace sweep table of
# docs/optimizer.md (one line per maneuver goes to stderr).
#
#   scripts/sweep.sh [COUNT [SEED [BASIS]]]   (defaults 200, 1 and the default basis;
#                                             BASIS: piecewise_linear, shaped_step or
#                                             bang_coast_bang)
#
# Environment: BUILD_DIR (default build-bench); SWEEP_ENGINE=1 also flies every feasible plan on
# the tests' independent engine and prints how many meet the tolerances there; SWEEP_ONLY=KIND
# optimizes one kind of maneuver alone, SWEEP_SATURATION=avoid (or allowed) one saturation mode,
# SWEEP_INDEX=N maneuver N alone.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-bench}"

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSWINGFREE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build_dir" --target workspace_sweep -j2 >/dev/null

"$build_dir/bench/workspace_sweep" "${1:-200}" "${2:-1}" ${3:+"$3"}
