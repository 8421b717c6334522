#!/usr/bin/env bash
# Cache-hit throughput and latency of swingfree-server on loopback, measured with wrk.
# usage: scripts/bench_http.sh [BUILD_DIR] [DURATION_S] [CONNECTIONS]
# Starts the server (its default solver, the optimizer) on a free port with a temporary database,
# computes one maneuver, then runs wrk against GET /v1/maneuvers/{key} and against POST
# /v1/maneuvers of the same request (both cache hits). Prints requests/s and p50/p99 latency for
# each; docs/benchmarks.md ("Service") records the figures.
set -euo pipefail

BUILD_DIR=${1:-build}
DURATION=${2:-10}
CONNECTIONS=${3:-16}
SERVER="$BUILD_DIR/server/swingfree-server"
[[ -x "$SERVER" ]] || { echo "no $SERVER; build the swingfree-server target first" >&2; exit 2; }
command -v wrk > /dev/null || { echo "wrk not found (apt-get install wrk)" >&2; exit 2; }

WORK=$(mktemp -d "${TMPDIR:-/tmp}/swingfree-bench.XXXXXX")
PID=""
trap '[[ -n "$PID" ]] && kill "$PID" 2>/dev/null; wait 2>/dev/null; rm -rf "$WORK"' EXIT

source "$(dirname "$0")/bench_server.sh"
start_bench_server "$SERVER"
BASE="http://127.0.0.1:$PORT"

# The paper's test maneuver, optimized once by the service's optimizer; then only cache hits.
REQUEST='{"start":{"slew":0,"luff":65,"hoist":1.0},"end":{"slew":40,"luff":35,"hoist":1.0},"model":"paper-servo","objective":"residual","options":{"max_duration":4.7}}'
KEY=$(curl -s -X POST -H 'Content-Type: application/json' --data-binary "$REQUEST" \
  "$BASE/v1/maneuvers?wait=60" | jq -r .key)
[[ ${#KEY} == 64 ]] || { echo "could not compute the benchmark maneuver" >&2; exit 1; }
BYTES=$(curl -s "$BASE/v1/maneuvers/$KEY" | wc -c)

cat > "$WORK/post.lua" <<LUA
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '$REQUEST'
LUA

# report LABEL wrk-args...: one wrk run, summarized as "label  req/s  p50  p99".
report() {
  local label=$1
  shift
  wrk -t2 -c"$CONNECTIONS" -d"${DURATION}s" --latency "$@" > "$WORK/wrk.txt"
  local rps p50 p99 errors
  rps=$(awk '/^Requests\/sec:/ {print $2}' "$WORK/wrk.txt")
  p50=$(awk '$1 == "50%" {print $2}' "$WORK/wrk.txt")
  p99=$(awk '$1 == "99%" {print $2}' "$WORK/wrk.txt")
  errors=$(grep -E 'Non-2xx|Socket errors' "$WORK/wrk.txt" || true)
  printf '%-34s %10s req/s   p50 %-9s p99 %-9s %s\n' "$label" "$rps" "$p50" "$p99" "$errors"
}

echo "swingfree-server cache hits: wrk -t2 -c$CONNECTIONS -d${DURATION}s, $(nproc) cores, maneuver JSON $BYTES bytes"
report "GET /v1/maneuvers/{key}" "$BASE/v1/maneuvers/$KEY"
report "POST /v1/maneuvers (cached)" -s "$WORK/post.lua" "$BASE/v1/maneuvers"
report "GET /healthz" "$BASE/healthz"
