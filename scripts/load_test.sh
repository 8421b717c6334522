#!/usr/bin/env bash
# The load and abuse figures of docs/benchmarks.md ("Under load and abuse"): every abuse scenario
# of tests/load/abuse.py, then the mixed load for SECONDS (default 60), against BUILD_DIR's
# swingfree-server. Each prints its figures and fails on a missed bound.
# usage: scripts/load_test.sh [BUILD_DIR] [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build}
SECONDS_OF_LOAD=${2:-60}
SERVER="$BUILD_DIR/server/swingfree-server"
[[ -x "$SERVER" ]] || { echo "no $SERVER; build the swingfree-server target first" >&2; exit 2; }
for scenario in half_request_lines idle_connections slow_headers oversized stalled_body \
    large_diagnoses; do
  python3 tests/load/abuse.py "$scenario" "$SERVER"
done
python3 tests/load/mixed_load.py "$SERVER" "$SECONDS_OF_LOAD"
