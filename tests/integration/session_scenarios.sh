#!/usr/bin/env bash
# Live sessions against the real swingfree-server binary: driven step by step they must give
# /v1/simulate's run of the same command history; their lifecycle, limits, errors and score.
# usage: session_scenarios.sh SCENARIO SERVER_BIN
# Each scenario is its own CTest entry (tests/integration/CMakeLists.txt).
SCENARIO=$1
SERVER_BIN=$2
source "$(dirname "$0")/lib.sh"

START='{"slew":10,"luff":60,"hoist":1.2}'

# create_session [model]: POST /v1/sessions; sets SESSION to its id.
create_session() {
  expect_status "$(request POST /v1/sessions --data-binary "{\"model\":\"${1:-paper-servo}\",\"start\":$START}")" 201 "create"
  SESSION=$(field .id)
}

# advance DURATION SLEW LUFF HOIST: one held chunk; the answer stays in $WORK/body.
advance() {
  expect_status "$(request POST "/v1/sessions/$SESSION/advance" --data-binary \
    "{\"duration_s\":$1,\"slew_rate\":$2,\"luff_rate\":$3,\"hoist_rate\":$4}")" 200 "advance $*"
}

# The driving of the equivalence scenarios: duration, slew, luff, hoist rates per chunk.
CHUNKS=(
  "0.1 6 0 0" "0.02 6 -3 0.05" "0.37 8 -4 0.05" "0.05 0 -4 0" "1 -3 0 -0.04"
  "0.01 0 0 0" "0.5 2 5 0" "0.2 0 0 0.1" "1 0 0 0" "0.3 -7 2 -0.02"
)

# drive_and_compare MODEL: drives a session through CHUNKS, then runs /v1/simulate on the same
# piecewise-constant history (two CSV rows per chunk) and compares every sample.
drive_and_compare() {
  local model=$1 k=0 n csv="t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate"
  create_session "$model"
  for chunk in "${CHUNKS[@]}"; do
    read -r d s l h <<< "$chunk"
    advance "$d" "$s" "$l" "$h"
    n=$(field .samples)
    awk -v t="$(field '.run.t[0]')" -v k="$k" 'BEGIN{exit !(t == k/100)}' \
      || fail "chunk '$chunk' starts at $(field '.run.t[0]'), expected sample $k"
    # Knot times as the server computes them: sample index / sample rate, 17 digits.
    csv+=$(awk -v k0="$k" -v k1="$((k + n))" -v s="$s" -v l="$l" -v h="$h" \
      'BEGIN{printf "\n%.17g,%s,%s,%s\n%.17g,%s,%s,%s", k0/100, s, l, h, k1/100, s, l, h}')
    k=$((k + n))
  done
  expect_status "$(request GET "/v1/sessions/$SESSION")" 200 "history"
  cp "$WORK/body" "$WORK/session.json"
  [[ "$(jq '.samples' "$WORK/session.json")" == "$k" ]] || fail "history holds $(jq .samples "$WORK/session.json") samples, expected $k"
  local duration
  duration=$(awk -v k="$k" 'BEGIN{printf "%.17g", k/100}')
  jq -n --arg csv "$csv" --arg model "$model" --argjson start "$START" --argjson d "$duration" \
    '{model: $model, start: $start, commands_csv: $csv, duration: $d, sample_hz: 100}' > "$WORK/sim.json"
  expect_status "$(request POST /v1/simulate --data-binary @"$WORK/sim.json")" 200 "simulate"
  cp "$WORK/body" "$WORK/simulate.json"
  [[ "$(jq '.samples' "$WORK/simulate.json")" == "$((k + 1))" ]] || fail "simulate gave $(jq .samples "$WORK/simulate.json") samples"
  # Largest difference over every column and sample, and of the state against the last sample.
  local worst
  worst=$(jq -n --slurpfile a "$WORK/session.json" --slurpfile b "$WORK/simulate.json" '
    def absd(x; y): (x - y) | if . < 0 then -. else . end;
    ($a[0].run) as $s | ($b[0].run) as $r |
    ([ $s | keys[] as $c | range(0; $s.t | length) as $i | absd($s[$c][$i]; $r[$c][$i]) ] +
     [ ["slew","luff","hoist","swing_tangential","swing_radial"][] as $c |
       absd($a[0].state[$c]; $r[$c][-1]) ]) | max')
  awk -v w="$worst" 'BEGIN{exit !(w <= 1e-9)}' || fail "$model: session differs from /v1/simulate by $worst"
  # The run-log CSV of the history has a header and one row per sample.
  [[ "$(curl -s "$BASE/v1/sessions/$SESSION?format=csv" | wc -l)" == "$((k + 1))" ]] || fail "CSV rows"
  echo "$model: $k samples, largest difference to /v1/simulate $worst"
}

scenario_session_equals_simulate() {
  start_server
  drive_and_compare paper-servo
  drive_and_compare paper-ideal
}

scenario_session_lifecycle() {
  start_server
  create_session
  [[ "$(curl -s -o /dev/null -w '%header{location}' -H 'Content-Type: application/json' \
        --data-binary "{\"start\":$START}" "$BASE/v1/sessions")" == /v1/sessions/* ]] || fail "Location"
  awk -v l="$(field .state.luff)" 'BEGIN{exit !((l - 60)^2 < 1e-24)}' || fail "initial luff: $(body)"
  [[ "$(field .state.t)" == 0 ]] || fail "initial state: $(body)"
  advance 0.5 10 0 0
  [[ "$(field .samples)" == 50 && "$(field .state.t)" == 0.5 ]] || fail "advance: $(field .samples) samples, t $(field .state.t)"
  local slew_after
  slew_after=$(field .state.slew)
  advance 0.5 0 0 0
  # The servo keeps moving a little after the command stops, from where it was.
  awk -v a="$slew_after" -v b="$(field .state.slew)" -v r="$(field '.run.slew[0]')" \
    'BEGIN{exit !(b >= a && r == a)}' || fail "the second chunk did not continue: $(field '.run.slew[0]') vs $slew_after"
  expect_status "$(request GET "/v1/sessions/$SESSION")" 200 "get"
  [[ "$(field .samples)" == 100 && "$(field '.run.t | length')" == 100 ]] || fail "history"
  expect_status "$(request DELETE "/v1/sessions/$SESSION")" 204 "delete"
  expect_status "$(request GET "/v1/sessions/$SESSION")" 404 "deleted session"
  [[ "$(field .error.path)" == id ]] || fail "404 path: $(body)"
  expect_status "$(request DELETE "/v1/sessions/$SESSION")" 404 "deleted twice"
  curl -s "$BASE/metrics" > "$WORK/metrics"
  # Two were created (one for its Location header), one deleted.
  grep -q '^swingfree_sessions_active 1$' "$WORK/metrics" || fail "active gauge"
  grep -q '^swingfree_sessions_created_total 2$' "$WORK/metrics" || fail "created counter"
  grep -q '^swingfree_sessions_ended_total{reason="deleted"} 1$' "$WORK/metrics" || fail "deleted counter"
}

scenario_session_bad_input() {
  start_server
  # check_error METHOD PATH BODY STATUS PATH_OF_FIELD
  check_error() {
    expect_status "$(request "$1" "$2" --data-binary "$3")" "$4" "$1 $2 $3"
    [[ "$(field .error.path)" == "$5" ]] || fail "$3: path '$(field .error.path)', expected '$5'"
  }
  check_error POST /v1/sessions '{}' 400 start
  check_error POST /v1/sessions '{"start":{"slew":0,"luff":95,"hoist":1}}' 400 start.luff
  check_error POST /v1/sessions "{\"start\":$START,\"sample_hz\":0}" 400 sample_hz
  check_error POST /v1/sessions "{\"start\":$START,\"model\":\"no-such\"}" 400 model
  check_error POST /v1/sessions "{\"start\":$START,\"colour\":1}" 400 colour
  check_error POST /v1/sessions '{"start":' 400 start
  create_session
  check_error POST "/v1/sessions/$SESSION/advance" '{}' 400 duration_s
  check_error POST "/v1/sessions/$SESSION/advance" '{"duration_s":1.5}' 400 duration_s
  check_error POST "/v1/sessions/$SESSION/advance" '{"duration_s":0.015}' 400 duration_s
  check_error POST "/v1/sessions/$SESSION/advance" '{"duration_s":0.1,"luff_rate":"up"}' 400 luff_rate
  check_error POST "/v1/sessions/$SESSION/advance" '{"duration_s":0.1,"hoist_rate":1e999}' 400 hoist_rate
  check_error POST "/v1/sessions/$SESSION/advance" '{"duration_s":0.1,"slew_rate":1000}' 400 slew_rate
  check_error POST "/v1/sessions/$SESSION/score" '{}' 400 end
  check_error POST "/v1/sessions/$SESSION/score" '{"end":{"slew":0,"luff":30}}' 400 end.hoist
  check_error POST /v1/sessions/0123/advance '{"duration_s":0.1}' 404 id
  expect_status "$(request GET "/v1/sessions/$SESSION?format=xml")" 400 "format"
  expect_status "$(request GET /healthz)" 200 "still healthy"
}

scenario_session_limits() {
  start_server --max-sessions 2 --session-idle-timeout 1
  create_session
  create_session
  local headers="$WORK/headers"
  [[ "$(curl -s -D "$headers" -o "$WORK/body" -w '%{http_code}' -H 'Content-Type: application/json' \
        --data-binary "{\"start\":$START}" "$BASE/v1/sessions")" == 503 ]] || fail "third session: $(body)"
  grep -qi '^Retry-After: [0-9]' "$headers" || fail "no Retry-After"
  [[ "$(field .error.code)" == too_many_sessions ]] || fail "code: $(body)"
  # Idle sessions end after the timeout and free their slots.
  sleep 1.2
  expect_status "$(request GET "/v1/sessions/$SESSION")" 404 "idle session"
  create_session
  curl -s "$BASE/metrics" | grep -q '^swingfree_sessions_ended_total{reason="idle"} 2$' || fail "idle counter"
  curl -s "$BASE/metrics" | grep -q '^swingfree_sessions_refused_total 1$' || fail "refused counter"
}

scenario_session_score() {
  # The stand-in solver makes the optimal maneuver take a known, short time.
  start_server --workers 1
  create_session paper-ideal
  advance 1 20 -10 0
  advance 1 20 -10 0
  advance 1 0 0 0
  advance 1 0 0 0
  local score='{"end":{"slew":50,"luff":40,"hoist":1.2},"options":{"max_duration":3,"simulated_duration":2000}}'
  expect_status "$(request POST "/v1/sessions/$SESSION/score" --data-binary "$score")" 200 "score"
  [[ "$(field .trainee.command_end_s)" == 2 ]] || fail "trainee command end: $(body)"
  # 2 s at 20 deg/s from 10 deg ends at 50: the ideal crane has no joint error.
  awk -v e="$(field .trainee.final_joint_error.slew_deg)" 'BEGIN{exit !(e*e < 1e-18)}' || fail "slew error: $(body)"
  [[ "$(field .trainee.residual_amplitude_tangential_deg)" != null ]] || fail "residual: $(body)"
  if [[ "$(field .optimal.ready)" == false ]]; then
    [[ "$(field .optimal.job_url)" == /v1/jobs/* ]] || fail "no job url: $(body)"
    wait_job_state "$(field .optimal.job.id)" done 30
    expect_status "$(request POST "/v1/sessions/$SESSION/score" --data-binary "$score")" 200 "score again"
  fi
  [[ "$(field .optimal.ready)" == true ]] || fail "optimal not ready: $(body)"
  [[ "$(field .optimal.maneuver_url)" == /v1/maneuvers/* ]] || fail "maneuver url: $(body)"
  [[ "$(field .optimal.command_end_s)" != null && "$(field .optimal.residual_cost_deg_s)" != null ]] \
    || fail "optimal figures: $(body)"
}

"scenario_$SCENARIO"
echo "PASS: $SCENARIO"
