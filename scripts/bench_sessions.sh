#!/usr/bin/env bash
# Live sessions under load on loopback: SESSIONS sessions, each advancing 1/HZ s of crane time
# at HZ requests per second of wall time, for SECONDS. Starts swingfree-server on a free port
# with a temporary database and runs the `session_load` client against it; prints the round-trip
# percentiles and how many sessions fell behind. docs/benchmarks.md ("Live sessions") records them.
# usage: scripts/bench_sessions.sh [BUILD_DIR] [SESSIONS] [HZ] [SECONDS]
set -euo pipefail

BUILD_DIR=${1:-build}
SESSIONS=${2:-50}
HZ=${3:-50}
SECONDS_RUN=${4:-20}
SERVER="$BUILD_DIR/server/swingfree-server"
CLIENT="$BUILD_DIR/bench/session_load"
for bin in "$SERVER" "$CLIENT"; do
  [[ -x "$bin" ]] || { echo "no $bin; build the swingfree-server and session_load targets" >&2; exit 2; }
done

WORK=$(mktemp -d "${TMPDIR:-/tmp}/swingfree-bench.XXXXXX")
PID=""
trap '[[ -n "$PID" ]] && kill "$PID" 2>/dev/null; wait 2>/dev/null; rm -rf "$WORK"' EXIT

source "$(dirname "$0")/bench_server.sh"
start_bench_server "$SERVER" --max-sessions "$SESSIONS"

echo "cpus: $(nproc), load before: $(cut -d' ' -f1-3 /proc/loadavg)"
# Independent trainees (ticks spread over the period), then the worst case: every tick at once.
"$CLIENT" --port "$PORT" --sessions "$SESSIONS" --hz "$HZ" --seconds "$SECONDS_RUN"
"$CLIENT" --port "$PORT" --sessions "$SESSIONS" --hz "$HZ" --seconds "$SECONDS_RUN" --in-phase
