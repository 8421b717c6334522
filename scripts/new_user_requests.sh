#!/usr/bin/env bash
# Builds `new_user_requests` in Release and prints the table of docs/optimizer.md, "What a new
# user sees": the first requests a new user tries, with and without max_duration.
#
#   scripts/new_user_requests.sh
#
# Environment: BUILD_DIR (default build-bench).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-bench}"

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSWINGFREE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build_dir" --target new_user_requests -j2 >/dev/null

"$build_dir/bench/new_user_requests"
