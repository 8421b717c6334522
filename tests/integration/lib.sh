# Helpers for the integration scenarios: start the real swingfree-server on a free loopback port
# with a database in a fresh temporary directory, talk to it with curl, inspect it with sqlite3
# and jq. Sourced by scenarios.sh; every wait is bounded.
set -euo pipefail

WORK=$(mktemp -d "${TMPDIR:-/tmp}/swingfree-it.XXXXXX")
DB="$WORK/swingfree.db"
SERVER_PID=""
BASE=""

cleanup() {
  if [[ -n "$SERVER_PID" ]] && kill -0 "$SERVER_PID" 2>/dev/null; then
    kill -9 "$SERVER_PID" 2>/dev/null || true
    wait "$SERVER_PID" 2>/dev/null || true
  fi
  rm -rf "$WORK"
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  if [[ -f "$WORK/server.err" ]]; then
    echo "--- server stderr:" >&2
    tail -20 "$WORK/server.err" >&2
  fi
  exit 1
}

# start_server [extra options...]: starts the server (port 0; the solver is $SOLVER, by default
# the simulation stand-in whose jobs take a controllable time) and waits until /readyz answers 200.
start_server() {
  : > "$WORK/server.out"
  "$SERVER_BIN" --host 127.0.0.1 --port 0 --db "$DB" --solver "${SOLVER:-simulate}" "$@" \
    > "$WORK/server.out" 2>> "$WORK/server.err" &
  SERVER_PID=$!
  local port=""
  for _ in $(seq 100); do
    port=$(sed -n 's/^listening on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$WORK/server.out")
    [[ -n "$port" ]] && break
    kill -0 "$SERVER_PID" 2>/dev/null || fail "server exited during start-up"
    sleep 0.1
  done
  [[ -n "$port" ]] || fail "server did not print its port within 10 s"
  BASE="http://127.0.0.1:$port"
  for _ in $(seq 100); do
    [[ "$(curl -s -o /dev/null -w '%{http_code}' "$BASE/readyz")" == 200 ]] && return 0
    sleep 0.1
  done
  fail "server not ready within 10 s"
}

stop_server() {
  kill -TERM "$SERVER_PID"
  wait "$SERVER_PID" || fail "server exited with status $? on SIGTERM"
  SERVER_PID=""
}

kill9_server() {
  kill -9 "$SERVER_PID"
  wait "$SERVER_PID" 2>/dev/null || true
  SERVER_PID=""
}

# request METHOD PATH [curl args...]: the body goes to $WORK/body, the status is printed.
request() {
  local method=$1 path=$2
  shift 2
  curl -s --max-time 30 -o "$WORK/body" -w '%{http_code}' -X "$method" \
    -H 'Content-Type: application/json' "$@" "$BASE$path"
}

# submit JSON [query]: POST /v1/maneuvers; prints the status.
submit() {
  request POST "/v1/maneuvers${2:-}" --data-binary "$1"
}

body() { cat "$WORK/body"; }
field() { jq -r "$1" "$WORK/body"; }

expect_status() {
  local got=$1 want=$2 what=$3
  [[ "$got" == "$want" ]] || fail "$what: status $got, expected $want; body: $(body)"
}

# wait_job_state ID STATE [seconds]: polls GET /v1/jobs/ID until it reports STATE.
wait_job_state() {
  local id=$1 state=$2 limit=${3:-30} s=""
  for _ in $(seq $((limit * 10))); do
    expect_status "$(request GET "/v1/jobs/$id")" 200 "GET /v1/jobs/$id"
    s=$(field .state)
    [[ "$s" == "$state" ]] && return 0
    sleep 0.1
  done
  fail "job $id is '$s' after ${limit} s, expected '$state'"
}

sql() { sqlite3 -batch "$DB" "$1"; }

# A request whose job takes roughly SECONDS of simulation work (about 0.5 ms per simulated
# second on this machine); distinct end slews give distinct keys.
slow_request() {
  local simulated=$1 end_slew=${2:-30}
  printf '{"start":{"slew":0,"luff":45,"hoist":1},"end":{"slew":%s,"luff":40,"hoist":1},"model":"paper-ideal","options":{"simulated_duration":%s}}' \
    "$end_slew" "$simulated"
}
