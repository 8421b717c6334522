#!/usr/bin/env bash
# Integration scenarios against the real swingfree-server binary.
# usage: scenarios.sh SCENARIO SERVER_BIN [OPENAPI_YAML]
# Each scenario is its own CTest entry (tests/integration/CMakeLists.txt).
SCENARIO=$1
SERVER_BIN=$2
OPENAPI_YAML=${3:-}
source "$(dirname "$0")/lib.sh"

scenario_submit_poll_done() {
  start_server --workers 2
  local req
  req=$(slow_request 200)
  local status
  status=$(request POST /v1/maneuvers -D "$WORK/headers" --data-binary "$req")
  expect_status "$status" 202 "first submit"
  local id key
  id=$(field .id)
  key=$(field .key)
  grep -qi "^Location: /v1/jobs/$id" "$WORK/headers" || fail "no Location header: $(cat "$WORK/headers")"
  [[ ${#key} == 64 ]] || fail "key '$key' is not a SHA-256 hex digest"
  wait_job_state "$id" done
  [[ "$(field .maneuver_url)" == "/v1/maneuvers/$key" ]] || fail "maneuver_url: $(body)"
  [[ "$(field .progress)" == 1 ]] || fail "progress of a done job: $(field .progress)"

  expect_status "$(request GET "/v1/maneuvers/$key")" 200 "GET maneuver"
  [[ "$(field .key)" == "$key" ]] || fail "maneuver key"
  [[ "$(field '.result.commands.t | length')" == 501 ]] || fail "501 command samples expected"
  [[ "$(field '.request.end.slew')" == 30 ]] || fail "canonical request: $(field .request)"

  expect_status "$(request GET "/v1/maneuvers/$key?format=csv")" 200 "GET CSV"
  [[ "$(head -1 "$WORK/body")" == "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate" ]] || fail "CSV header"
  [[ "$(wc -l < "$WORK/body")" == 502 ]] || fail "CSV rows: $(wc -l < "$WORK/body")"
  cp "$WORK/body" "$WORK/by_param.csv"
  expect_status "$(request GET "/v1/maneuvers/$key" -H 'Accept: text/csv')" 200 "GET CSV by Accept"
  cmp -s "$WORK/body" "$WORK/by_param.csv" || fail "Accept: text/csv and ?format=csv differ"

  expect_status "$(submit "$req")" 200 "second submit (cache)"
  [[ "$(field .key)" == "$key" ]] || fail "cached maneuver key"
  curl -s "$BASE/metrics" | grep -qx 'swingfree_cache_hits_total 1' || fail "cache hit not counted"
}

scenario_single_flight() {
  start_server --workers 2
  local req i
  req=$(slow_request 6000)
  for i in $(seq 20); do
    curl -s --max-time 30 -o "$WORK/r$i" -w '%{http_code}\n' -X POST --data-binary "$req" \
      "$BASE/v1/maneuvers" > "$WORK/status_$i" &
  done
  wait $(jobs -p | grep -v "^$SERVER_PID\$") 2>/dev/null || true
  local ids
  ids=$(for i in $(seq 20); do jq -r .id "$WORK/r$i"; done | sort -u)
  [[ "$(cat "$WORK"/status_* | sort -u)" == 202 ]] || fail "statuses: $(cat "$WORK"/status_* | sort | uniq -c)"
  [[ "$(echo "$ids" | wc -l)" == 1 ]] || fail "20 identical submits gave jobs: $ids"
  [[ "$(sql 'SELECT count(*) FROM jobs')" == 1 ]] || fail "jobs in the database: $(sql 'SELECT count(*) FROM jobs')"
  wait_job_state "$ids" done 60
  [[ "$(sql 'SELECT count(*) FROM maneuvers')" == 1 ]] || fail "maneuvers cached"
  curl -s "$BASE/metrics" | grep -qx 'swingfree_jobs_finished_total{state="done"} 1' \
    || fail "expected exactly one optimization: $(curl -s "$BASE/metrics" | grep jobs_finished)"
}

scenario_restart_serves_cache() {
  start_server
  local req key
  req=$(slow_request 100)
  expect_status "$(submit "$req" '?wait=20')" 200 "submit with wait"
  key=$(field .key)
  stop_server
  start_server
  expect_status "$(submit "$req")" 200 "submit after restart"
  [[ "$(field .key)" == "$key" ]] || fail "key changed across restart"
  expect_status "$(request GET "/v1/maneuvers/$key")" 200 "GET after restart"
}

scenario_kill9_mid_job() {
  start_server --workers 1
  expect_status "$(submit "$(slow_request 10000)")" 202 "submit"
  local id
  id=$(field .id)
  wait_job_state "$id" running
  kill9_server
  [[ "$(sql 'PRAGMA integrity_check')" == ok ]] || fail "integrity_check after kill -9"
  [[ "$(sql "SELECT state FROM jobs WHERE id = $id")" == running ]] || fail "job state after kill"
  start_server --workers 1
  wait_job_state "$id" done 60
  expect_status "$(request GET "$(field .maneuver_url)")" 200 "maneuver of the resumed job"
  [[ "$(sql 'PRAGMA integrity_check')" == ok ]] || fail "integrity_check after resume"
}

# kill -9 at seeded random moments while clients submit: the file stays consistent and every
# job acknowledged with a 202 is still there after the crash.
scenario_kill9_keeps_acknowledged_jobs() {
  RANDOM=4242
  local round i total=0
  for round in 1 2 3; do
    start_server --workers 2 --queue-limit 1000
    rm -f "$WORK"/ack_*
    for i in $(seq 30); do
      (
        code=$(curl -s --max-time 10 -o "$WORK/ack_body_${round}_$i" -w '%{http_code}' -X POST \
          --data-binary "$(slow_request 50 $((round * 100 + i)))" "$BASE/v1/maneuvers" || true)
        [[ "$code" == 202 ]] && jq -r .id "$WORK/ack_body_${round}_$i" >> "$WORK/ack_ids_$round"
      ) &
    done
    sleep "0.$((RANDOM % 9 + 1))"
    kill9_server
    wait 2>/dev/null || true
    [[ "$(sql 'PRAGMA integrity_check')" == ok ]] || fail "integrity_check, round $round"
    local n=0 id
    if [[ -f "$WORK/ack_ids_$round" ]]; then
      while read -r id; do
        [[ "$(sql "SELECT count(*) FROM jobs WHERE id = $id")" == 1 ]] || fail "acknowledged job $id lost"
        n=$((n + 1))
      done < "$WORK/ack_ids_$round"
    fi
    echo "round $round: $n acknowledged jobs present after kill -9"
    total=$((total + n))
  done
  [[ $total -gt 0 ]] || fail "no submission was acknowledged before the kills"
  start_server --workers 2 --queue-limit 1000
  for _ in $(seq 300); do
    [[ "$(sql "SELECT count(*) FROM jobs WHERE state IN ('queued', 'running')")" == 0 ]] && break
    sleep 0.1
  done
  [[ "$(sql "SELECT count(*) FROM jobs WHERE state != 'done'")" == 0 ]] || fail "jobs not done after recovery"
  [[ "$(sql "SELECT count(*) FROM jobs j LEFT JOIN maneuvers m ON m.key = j.key WHERE m.key IS NULL")" == 0 ]] \
    || fail "a done job without its maneuver"
}

scenario_cancel() {
  start_server --workers 1
  expect_status "$(submit "$(slow_request 40000 30)")" 202 "submit A"
  local a b
  a=$(field .id)
  expect_status "$(submit "$(slow_request 40000 31)")" 202 "submit B"
  b=$(field .id)
  wait_job_state "$a" running
  expect_status "$(request DELETE "/v1/jobs/$b")" 200 "cancel queued B"
  [[ "$(field .state)" == cancelled ]] || fail "B: $(body)"
  expect_status "$(request DELETE "/v1/jobs/$a")" 200 "cancel running A"
  [[ "$(field .state)" == cancelled ]] || fail "A not cancelled when DELETE returned: $(body)"
  [[ "$(field .error)" == "cancelled by client" ]] || fail "A error: $(body)"
  expect_status "$(request DELETE "/v1/jobs/$a")" 409 "cancel again"
  [[ "$(field .error.code)" == job_finished ]] || fail "409 body: $(body)"
  expect_status "$(request DELETE "/v1/jobs/999")" 404 "cancel unknown"
  [[ "$(sql 'SELECT count(*) FROM maneuvers')" == 0 ]] || fail "a cancelled job left a maneuver"
}

scenario_queue_full() {
  start_server --workers 1 --queue-limit 1
  expect_status "$(submit "$(slow_request 40000 30)")" 202 "A"
  local a b
  a=$(field .id)
  wait_job_state "$a" running
  expect_status "$(submit "$(slow_request 40000 31)")" 202 "B"
  b=$(field .id)
  local status
  status=$(request POST /v1/maneuvers -D "$WORK/headers" --data-binary "$(slow_request 40000 32)")
  expect_status "$status" 503 "C with a full queue"
  [[ "$(field .error.code)" == queue_full ]] || fail "503 body: $(body)"
  grep -qi '^Retry-After: [0-9]' "$WORK/headers" || fail "no Retry-After: $(cat "$WORK/headers")"
  expect_status "$(submit "$(slow_request 40000 31)")" 202 "B again joins its job"
  [[ "$(field .id)" == "$b" ]] || fail "B again got another job"
  request DELETE "/v1/jobs/$a" > /dev/null
  request DELETE "/v1/jobs/$b" > /dev/null
}

scenario_job_timeout() {
  start_server --workers 1 --job-timeout 0.5
  expect_status "$(submit "$(slow_request 40000)")" 202 "submit"
  wait_job_state "$(field .id)" failed 10
  [[ "$(field .error)" == "job exceeded its time limit of 0.5 s" ]] || fail "error: $(body)"
}

# expect_error STATUS CODE PATH BODY
expect_error() {
  local status
  status=$(submit "$4")
  expect_status "$status" "$1" "body $4"
  [[ "$(field .error.code)" == "$2" ]] || fail "code for $4: $(body)"
  [[ "$(field .error.path)" == "$3" ]] || fail "path for $4: $(body)"
  [[ -n "$(field .error.message)" ]] || fail "no message for $4"
}

scenario_bad_input() {
  start_server
  local end='"end":{"slew":30,"luff":40,"hoist":1}'
  expect_error 400 invalid_json start '{"start":'
  expect_error 400 wrong_type start.hoist "{\"start\":{\"slew\":0,\"luff\":45,\"hoist\":\"1\"},$end}"
  expect_error 400 missing_field end '{"start":{"slew":0,"luff":45,"hoist":1}}'
  expect_error 400 missing_field start.luff "{\"start\":{\"slew\":0,\"hoist\":1},$end}"
  expect_error 400 invalid_json start.slew "{\"start\":{\"slew\":NaN,\"luff\":45,\"hoist\":1},$end}"
  expect_error 400 invalid_json start.luff "{\"start\":{\"slew\":0,\"luff\":Infinity,\"hoist\":1},$end}"
  expect_error 400 invalid_json start.luff "{\"start\":{\"slew\":0,\"luff\":1e999,\"hoist\":1},$end}"
  expect_error 400 out_of_range start.luff "{\"start\":{\"slew\":0,\"luff\":95,\"hoist\":1},$end}"
  expect_error 400 out_of_range start.hoist "{\"start\":{\"slew\":0,\"luff\":45,\"hoist\":0},$end}"
  expect_error 400 unknown_field start.elbow "{\"start\":{\"slew\":0,\"luff\":45,\"hoist\":1,\"elbow\":1},$end}"
  expect_error 400 invalid_value model "{\"start\":{\"slew\":0,\"luff\":45,\"hoist\":1},$end,\"model\":\"crane\"}"
  expect_error 400 wrong_type "" '[1,2]'
  head -c 10485760 /dev/zero | tr '\0' ' ' > "$WORK/huge.json"
  local status
  status=$(request POST /v1/maneuvers --data-binary "@$WORK/huge.json")
  expect_status "$status" 413 "10 MB body"
  [[ "$(field .error.code)" == payload_too_large ]] || fail "413 body: $(body)"
  expect_status "$(request GET /v1/maneuvers/zz)" 404 "unknown maneuver"
  expect_status "$(request GET '/v1/maneuvers?limit=abc')" 400 "bad limit"
  [[ "$(field .error.path)" == limit ]] || fail "limit path: $(body)"
  expect_status "$(submit "{\"start\":{\"slew\":0,\"luff\":45,\"hoist\":1},$end}" '?wait=x')" 400 "bad wait"
  # Still healthy and serving.
  expect_status "$(request GET /healthz)" 200 "healthz after bad input"
  expect_status "$(submit "$(slow_request 20)" '?wait=20')" 200 "valid request after bad input"
  [[ "$(sql 'SELECT count(*) FROM jobs')" == 1 ]] || fail "bad input created jobs"
}

scenario_documents_and_listing() {
  start_server --workers 2
  local i
  for i in 1 2 3; do expect_status "$(submit "$(slow_request 20 "$i")" '?wait=20')" 200 "maneuver $i"; done
  expect_status "$(request GET '/v1/maneuvers?limit=2')" 200 "first page"
  [[ "$(field '.maneuvers | length')" == 2 ]] || fail "page 1: $(body)"
  local cursor
  cursor=$(field .next_cursor)
  expect_status "$(request GET "/v1/maneuvers?limit=2&cursor=$cursor")" 200 "second page"
  [[ "$(field '.maneuvers | length')" == 1 && "$(field .next_cursor)" == null ]] || fail "page 2: $(body)"
  # Diagnoses live in the same table (solver version swingfree-diag/6): interleave some with the
  # maneuvers' keys (before the first, two after each of the first two) and page one at a time.
  # Every page that has a next_cursor is full, and the pages list each maneuver once, in order.
  local keys k
  keys=$(sql 'SELECT key FROM maneuvers ORDER BY key' | tr '\n' ' ')
  for k in 0 $(echo "$keys" | cut -d' ' -f1-2); do
    for suffix in a b; do
      sql "INSERT INTO maneuvers VALUES ('${k}${suffix}', '{\"diagnosis\":{}}', '{}', 0, 'swingfree-diag/6')"
    done
  done
  local listed="" page
  cursor=""
  for page in 1 2 3 4; do
    expect_status "$(request GET "/v1/maneuvers?limit=1${cursor:+&cursor=$cursor}")" 200 "page $page of 1"
    listed+="$(field '.maneuvers[].key') "
    cursor=$(field '.next_cursor // empty')
    if [[ -n "$cursor" ]]; then
      [[ "$(field '.maneuvers | length')" == 1 ]] || fail "page $page is short with a next_cursor: $(body)"
    else
      break
    fi
  done
  [[ "$listed" == "$keys" ]] || fail "pages listed '$listed', expected '$keys'"
  expect_status "$(request GET /v1/openapi.yaml)" 200 "openapi"
  cmp -s "$WORK/body" "$OPENAPI_YAML" || fail "served openapi.yaml differs from api/openapi.yaml"
  expect_status "$(request GET /v1/models)" 200 "models"
  [[ "$(field '[.models[].name] | join(",")')" == paper-servo,paper-ideal ]] || fail "models: $(body)"
  # The presets list Table 2 as printed, not unit round trips such as 0.024999999999999998.
  [[ "$(field '[.models[].model.actuators | .slew.kf, .luff.ki, .hoist.ki] | join(",")')" \
      == 0.0053,0.025,0.025,0.0053,0.025,0.025 ]] || fail "models' gains: $(body)"
  ! grep -Eq '[0-9]{15}' "$WORK/body" || fail "models: a number with 15 or more digits: $(body)"
  expect_status "$(request GET /metrics)" 200 "metrics"
  grep -q '^# TYPE swingfree_job_duration_seconds histogram$' "$WORK/body" || fail "histogram"
  grep -q '^swingfree_http_requests_total{route="/v1/maneuvers",status="200"} ' "$WORK/body" \
    || fail "request counter: $(grep requests_total "$WORK/body")"
}

# Ideal actuators integrate the command: a bang-coast-bang slew of 20 deg ends exactly 20 deg on.
scenario_simulate() {
  start_server
  local bcb='{"model":"paper-ideal","start":{"slew":10,"luff":45,"hoist":1},"bcb":{"slew":{"tp1":1,"tp2":1,"tf":4,"dist":20}},"duration":6}'
  expect_status "$(request POST /v1/simulate --data-binary "$bcb")" 200 "simulate bcb"
  [[ "$(field .status)" == completed && "$(field .samples)" == 601 ]] || fail "run: $(field '.status, .samples')"
  jq -e '(.run.slew[-1] - 30 | fabs) < 1e-9 and (.run.luff[-1] - 45 | fabs) < 1e-9' "$WORK/body" > /dev/null \
    || fail "ideal slew does not end at 30 deg: $(field '.run.slew[-1]')"
  expect_status "$(request POST '/v1/simulate?format=csv' --data-binary "$bcb")" 200 "simulate CSV"
  [[ "$(head -1 "$WORK/body")" == t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,swing_tangential,swing_radial ]] \
    || fail "run-log header: $(head -1 "$WORK/body")"
  [[ "$(wc -l < "$WORK/body")" == 602 ]] || fail "CSV rows"
  # The command columns of that run, fed back as commands_csv, reproduce it.
  local csv
  csv=$(cut -d, -f1-4 "$WORK/body" | jq -Rs .)
  cp "$WORK/body" "$WORK/bcb_run.csv"
  expect_status "$(request POST '/v1/simulate?format=csv' --data-binary "{\"model\":\"paper-ideal\",\"start\":{\"slew\":10,\"luff\":45,\"hoist\":1},\"commands_csv\":$csv,\"duration\":6}")" 200 "simulate commands_csv"
  # Equal to the CSV's 9 significant digits (the rates are rounded there), so within 1e-6.
  local diff
  diff=$(paste -d, "$WORK/body" "$WORK/bcb_run.csv" | awk -F, 'NR > 1 {
      for (i = 1; i <= 9; i++) { d = $i - $(i + 9); if (d < 0) d = -d; if (d > m) m = d } }
      END { printf "%.3g", m }')
  awk -v d="$diff" 'BEGIN { exit !(d < 1e-6) }' || fail "replayed commands differ by $diff"
  [[ "$(wc -l < "$WORK/body")" == 602 ]] || fail "replayed CSV rows"
  local start='"start":{"slew":10,"luff":45,"hoist":1}'
  expect_status "$(request POST /v1/simulate --data-binary "{$start}")" 400 "no commands"
  [[ "$(field .error.path)" == commands_csv ]] || fail "path: $(body)"
  expect_status "$(request POST /v1/simulate --data-binary "{$start,\"commands_csv\":\"t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\\n0,1,0,0\\n0.1,x,0,0\\n\"}")" 400 "bad CSV cell"
  [[ "$(field .error.path)" == "commands_csv: line 3, column cmd_slew_rate" ]] || fail "CSV path: $(body)"
  expect_status "$(request POST /v1/simulate --data-binary "{$start,\"bcb\":{\"slew\":{\"tp1\":1,\"tp2\":1,\"tf\":4,\"dist\":20}},\"duration\":5000}")" 400 "unbounded run"
  [[ "$(field .error.path)" == duration ]] || fail "duration path: $(body)"
}

scenario_command_line() {
  # Into a file: grep -q would stop reading at the first line and the rest of the text would
  # meet a closed pipe.
  "$SERVER_BIN" --help > "$WORK/help" || fail "--help exited with $?"
  grep -q '^usage: swingfree-server' "$WORK/help" || fail "--help: $(head -3 "$WORK/help")"
  grep -q -- '--max-connections N' "$WORK/help" || fail "--help lacks the connection limits"
  grep -q -- '--token-file PATH' "$WORK/help" || fail "--help lacks --token-file"
  local out
  set +e
  out=$("$SERVER_BIN" --port abc 2>&1); local rc=$?
  [[ $rc == 2 && "$out" == "swingfree-server: --port: 'abc' is not an integer in [0, 65535]" ]] \
    || fail "--port abc: rc $rc, '$out'"
  out=$(SWINGFREE_QUEUE_LIMIT=-3 "$SERVER_BIN" 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"SWINGFREE_QUEUE_LIMIT: '-3' is not an integer"* ]] || fail "env: rc $rc, '$out'"
  out=$("$SERVER_BIN" --frobnicate 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"unknown option '--frobnicate'"* ]] || fail "unknown option: rc $rc"
  set -e
  # The environment configures the server too.
  SWINGFREE_JOB_TIMEOUT=0.5 start_server --workers 1
  expect_status "$(submit "$(slow_request 40000)")" 202 "submit"
  wait_job_state "$(field .id)" failed 10
}

"scenario_$SCENARIO"
echo "PASS: $SCENARIO"
