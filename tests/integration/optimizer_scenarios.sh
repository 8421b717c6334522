#!/usr/bin/env bash
# Integration scenarios with the real optimizer behind the service, and the CLI's offline
# precompute and remote request commands.
# usage: optimizer_scenarios.sh SCENARIO SERVER_BIN SWINGFREE_BIN EXAMPLES_DIR
SCENARIO=$1
SERVER_BIN=$2
CLI_BIN=$3
EXAMPLES=$4
SOLVER=optimizer
source "$(dirname "$0")/lib.sh"

# The seed paper's test maneuver, residual objective (the paper's problem).
paper_residual_request() {
  jq -c '.objective = "residual" | .options = {"saturation": "allowed", "max_duration": 4.7}' \
    "$EXAMPLES/paper_request.json"
}

scenario_optimizer_end_to_end() {
  start_server --workers 2
  expect_status "$(submit "$(paper_residual_request)" '?wait=60')" 200 "submit and wait"
  local key
  key=$(field .key)
  # The service's answer is the optimizer's: swing-free on the servo model.
  jq -e '.result.metrics.servo | (.residual_fraction_tangential_pct <= 1.0 and .residual_fraction_radial_pct <= 1.0)' \
    "$WORK/body" > /dev/null || fail "residual fractions: $(jq -c .result.metrics.servo "$WORK/body")"
  jq -e '.result.solver.version | startswith("swingfree-opt/")' "$WORK/body" > /dev/null \
    || fail "solver version"
  # Its command history flown again by `swingfree simulate` ends where the request asked.
  expect_status "$(request GET "/v1/maneuvers/$key?format=csv")" 200 "GET csv"
  cp "$WORK/body" "$WORK/cmd.csv"
  "$CLI_BIN" simulate --model paper-servo --commands "$WORK/cmd.csv" --start 0,65,1 \
    --out "$WORK/run.csv" || fail "simulate the served commands"
  local end_luff
  end_luff=$(tail -1 "$WORK/run.csv" | cut -d, -f6)
  awk -v l="$end_luff" 'BEGIN { exit !(l > 34.9 && l < 35.1) }' || fail "end luff $end_luff"

  # The remote CLI gets the same maneuver from the cache.
  paper_residual_request > "$WORK/req.json"
  "$CLI_BIN" request --server "$BASE" --request "$WORK/req.json" --wait --out "$WORK/m.json" \
    --commands-csv "$WORK/cmd2.csv" || fail "swingfree request"
  [[ "$(jq -r .key "$WORK/m.json")" == "$key" ]] || fail "remote request key"
  cmp -s "$WORK/cmd.csv" "$WORK/cmd2.csv" || fail "remote request CSV differs"
  # A bad request is the user's error: exit 2 naming the field.
  jq -c '.end.luff = 95' "$WORK/req.json" > "$WORK/bad.json"
  set +e
  local out rc
  out=$("$CLI_BIN" request --server "$BASE" --request "$WORK/bad.json" 2>&1); rc=$?
  set -e
  [[ $rc == 2 && "$out" == *"end.luff"* ]] || fail "bad request: rc $rc, '$out'"
}

# 50 requests: 5 end slews x 5 end luffs x 2 saturation options.
# 20 requests of the paper's residual problem (each ten polished BOBYQA starts, ~1 s).
write_grid() {
  cat > "$WORK/grid.json" <<'JSON'
{"start": {"slew": 0, "luff": 60, "hoist": 1.0},
 "end": {"slew": {"from": 10, "to": 50, "step": 10}, "luff": [30, 70], "hoist": 1.0},
 "model": "paper-servo", "objective": "residual",
 "options": [{"saturation": "allowed", "max_duration": 6.0},
             {"saturation": "avoid", "max_duration": 8.0}]}
JSON
}

scenario_precompute_resume() {
  write_grid
  "$CLI_BIN" precompute --grid "$WORK/grid.json" --db "$DB" --jobs 2 2> "$WORK/pre1.err" &
  local pid=$!
  # Interrupt once a few maneuvers are committed.
  for _ in $(seq 600); do
    [[ -f "$DB" ]] && (( $(sqlite3 -batch "$DB" 'SELECT count(*) FROM maneuvers' 2>/dev/null || echo 0) >= 5 )) && break
    sleep 0.1
  done
  kill -INT "$pid"
  set +e
  wait "$pid"; local rc=$?
  set -e
  local first
  first=$(sql 'SELECT count(*) FROM maneuvers')
  [[ $rc == 130 ]] || fail "interrupted precompute: exit $rc, expected 130; $(cat "$WORK/pre1.err")"
  (( first >= 5 && first < 20 )) || fail "after the interrupt: $first maneuvers"
  [[ "$(sql 'PRAGMA integrity_check')" == ok ]] || fail "integrity after interrupt"

  "$CLI_BIN" precompute --grid "$WORK/grid.json" --db "$DB" --jobs 2 2> "$WORK/pre2.err" \
    || fail "resumed precompute: $(cat "$WORK/pre2.err")"
  grep -q "$first already in" "$WORK/pre2.err" || fail "resume did not skip: $(head -1 "$WORK/pre2.err")"
  [[ "$(sql 'SELECT count(*) FROM maneuvers')" == 20 ]] || fail "after resume: $(sql 'SELECT count(*) FROM maneuvers') maneuvers"

  # The server serves every grid request from the precomputed cache.
  start_server --workers 1
  local hits=0 slew luff options
  for slew in 10 20 30 40 50; do
    for luff in 30 70; do
      for options in '{"saturation":"allowed","max_duration":6.0}' '{"saturation":"avoid","max_duration":8.0}'; do
        expect_status "$(submit "{\"start\":{\"slew\":0,\"luff\":60,\"hoist\":1.0},\"end\":{\"slew\":$slew,\"luff\":$luff,\"hoist\":1.0},\"model\":\"paper-servo\",\"objective\":\"residual\",\"options\":$options}")" \
          200 "cached grid request slew $slew luff $luff"
        hits=$((hits + 1))
      done
    done
  done
  [[ $hits == 20 ]] || fail "$hits cache hits"
  [[ "$(sql 'SELECT count(*) FROM jobs')" == 0 ]] || fail "a grid request started a job"
}

scenario_precompute_bad_grid() {
  echo '{"start": {"slew": 0, "luff": 60, "hoist": 1}, "end": {"slew": {"from": 10, "to": 5, "step": 1}, "luff": 40, "hoist": 1}}' > "$WORK/g.json"
  set +e
  local out rc
  out=$("$CLI_BIN" precompute --grid "$WORK/g.json" --db "$DB" 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"end.slew.to: must be >= from"* ]] || fail "bad range: rc $rc, '$out'"
  echo '{"start": {"slew": 0, "luff": 60, "hoist": 1}, "end": {"slew": 10, "luff": 95, "hoist": 1}}' > "$WORK/g.json"
  out=$("$CLI_BIN" precompute --grid "$WORK/g.json" --db "$DB" 2>&1); rc=$?
  set -e
  [[ $rc == 2 && "$out" == *"end.luff"* ]] || fail "bad request in grid: rc $rc, '$out'"
  [[ ! -s "$DB" || "$(sql 'SELECT count(*) FROM maneuvers')" == 0 ]] || fail "a bad grid wrote maneuvers"
}

# The seed paper's story as a service job: runs flown on the servo crane, diagnosed against ideal
# actuators, name the servo model (its saturation, windup and creep).
scenario_diagnosis_job() {
  local i=0 spec
  for spec in '{"slew": {"tp1": 1.7, "tp2": 1.9, "tf": 4.6, "dist": 40}, "luff": {"tp1": 1.8, "tp2": 1.7, "tf": 4.0, "dist": -30}}' \
              '{"slew": {"tp1": 1.5, "tp2": 1.5, "tf": 4.0, "dist": -35}, "luff": {"tp1": 1.2, "tp2": 1.2, "tf": 3.0, "dist": 20}}' \
              '{"slew": {"tp1": 2.0, "tp2": 2.0, "tf": 5.0, "dist": 45}, "luff": {"tp1": 1.0, "tp2": 1.0, "tf": 2.5, "dist": 10}}'; do
    i=$((i + 1))
    echo "$spec" > "$WORK/bcb$i.json"
    "$CLI_BIN" simulate --model paper-servo --bcb "$WORK/bcb$i.json" --start 0,50,1 \
      --out "$WORK/run$i.csv" || fail "simulate run $i"
  done
  jq -n --rawfile r1 "$WORK/run1.csv" --rawfile r2 "$WORK/run2.csv" --rawfile r3 "$WORK/run3.csv" \
    '{model: "paper-ideal", runs: [{name: "r1", csv: $r1}, {name: "r2", csv: $r2}, {name: "r3", csv: $r3}]}' \
    > "$WORK/diagnosis.json"
  start_server --workers 2
  local status
  status=$(request POST /v1/diagnoses --data-binary @"$WORK/diagnosis.json")
  expect_status "$status" 202 "submit diagnosis"
  local id
  id=$(field .id)
  wait_job_state "$id" done 300
  local url
  url=$(field .diagnosis_url)
  [[ "$url" == /v1/diagnoses/* ]] || fail "job has no diagnosis_url: $(body)"
  expect_status "$(request GET "$url")" 200 "GET diagnosis"
  jq -e '.report.where.stage == "actuator" and (.report.verdict.effects | index("servo_model"))' \
    "$WORK/body" > /dev/null || fail "verdict: $(jq -c '{where: .report.where, verdict: .report.verdict}' "$WORK/body")"
  # Cached: the same body answers 200 at once; it is not a maneuver.
  expect_status "$(request POST /v1/diagnoses --data-binary @"$WORK/diagnosis.json")" 200 "cached diagnosis"
  expect_status "$(request GET "/v1/maneuvers/${url##*/}")" 404 "diagnosis as a maneuver"
  expect_status "$(request GET /v1/maneuvers)" 200 "list"
  [[ "$(field '.maneuvers | length')" == 0 ]] || fail "the diagnosis is listed as a maneuver"
  # Bad input names the field.
  expect_status "$(request POST /v1/diagnoses --data-binary '{"model": "paper-ideal", "runs": [{"name": "a", "csv": "t,x\n0,1\n"}]}')" 400 "bad run"
  [[ "$(field .error.path)" == "runs[0].csv"* ]] || fail "bad run path: $(body)"
}

# min_time with default options over HTTP: a short move is feasible and its job says so; the
# same move within 3.0 s (above its kinematic bound, below the shortest plan that meets the
# tolerances) is answered like any result, cached, and its job record says it missed the
# bound and which.
scenario_min_time_feasibility() {
  start_server --workers 2
  expect_status "$(submit '{"start": {"slew": 0, "luff": 65, "hoist": 1}, "end": {"slew": 40, "luff": 35, "hoist": 1}}')" 202 "submit paper case"
  local id
  id=$(field .id)
  wait_job_state "$id" done 120
  [[ "$(field .feasible)" == true && "$(field '.violations | length')" == 0 ]] ||
    fail "paper case job: $(body)"
  expect_status "$(request GET "$(field .maneuver_url)")" 200 "GET paper case"
  jq -e '.result.solver.feasible and .result.duration_s < .result.duration_yardstick_s and
         .result.request.options.max_duration == null and .result.axes.slew.basis == "piecewise_linear" and .result.duration_s <= 3.8' \
    "$WORK/body" > /dev/null || fail "paper case result: $(jq -c '.result | {duration_s, duration_yardstick_s, solver}' "$WORK/body")"

  local tight='{"start": {"slew": 0, "luff": 65, "hoist": 1}, "end": {"slew": 40, "luff": 35, "hoist": 1}, "options": {"max_duration": 3.0}}'
  expect_status "$(submit "$tight")" 202 "submit paper case within 3 s"
  id=$(field .id)
  wait_job_state "$id" done 120
  [[ "$(field .feasible)" == false ]] || fail "paper case within 3 s job says feasible: $(body)"
  jq -e '.violations | map(startswith("duration")) | any' "$WORK/body" > /dev/null ||
    fail "paper case within 3 s job names no duration violation: $(body)"
  expect_status "$(submit "$tight")" 200 "paper case within 3 s from the cache"
  [[ "$(field .result.solver.feasible)" == false ]] || fail "cached paper case within 3 s result"
}

"scenario_$SCENARIO"
echo "PASS: $SCENARIO"
