#!/usr/bin/env bash
# End-to-end tests of `swingfree optimize`, one scenario per CTest entry:
#   optimize_test.sh SCENARIO PATH/TO/swingfree EXAMPLES_DIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

scenario=$1
swingfree=$2
examples=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# expect_error_no_output "message part" args...: expect_error, and no result file was left.
expect_error_no_output() {
  expect_error "$@"
  [[ ! -e out.json ]] || fail "a failed run left out.json"
}

# residual_fractions RUN.CSV TF WINDOW_END: the tangential and radial residual swing fractions in %
# (max |swing| in (tf, window end] over max |swing| in [0, tf]), computed from the run log alone.
residual_fractions() {
  awk -F, -v tf="$2" -v we="$3" 'NR > 1 {
      e1 = $8 < 0 ? -$8 : $8; e2 = $9 < 0 ? -$9 : $9
      if ($1 <= tf) { if (e1 > p1) p1 = e1; if (e2 > p2) p2 = e2 }
      else if ($1 <= we + 1e-9) { if (e1 > r1) r1 = e1; if (e2 > r2) r2 = e2 }
    } END { printf "%.6f %.6f\n", 100 * r1 / p1, 100 * r2 / p2 }' "$1"
}

case $scenario in
  help)
    "$swingfree" --help | grep -q '^  optimize ' || fail "--help lists no optimize"
    "$swingfree" optimize --help >help.txt
    for word in --request --out --commands-csv min_time deg/s Ctrl-C; do
      grep -qF -- "$word" help.txt || fail "optimize --help lacks $word"
    done
    ;;

  commands_csv)
    # The paper case (servo, saturation allowed, min_time): the command CSV, simulated by
    # `swingfree simulate`, reproduces the metrics the result predicts on the servo model.
    "$swingfree" optimize --request "$examples/paper_request.json" --out m.json \
      --commands-csv cmd.csv 2>stderr.txt
    grep -q 'maneuver (reference [0-9.]* s); on the servo model residual' stderr.txt || fail "no summary on stderr"
    [[ $(head -1 cmd.csv) == "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate" ]] || fail "CSV header"
    [[ $(jq '.commands.t | length' m.json) -eq $(($(wc -l <cmd.csv) - 1)) ]] || fail "CSV rows"
    [[ $(jq -r '.request.objective' m.json) == min_time ]] || fail "request not echoed"
    [[ $(jq -r '.solver.version' m.json) == swingfree-opt/* ]] || fail "solver version"
    "$swingfree" simulate --model paper-servo --commands cmd.csv --start 0,65,1 --out run.csv
    tf=$(jq '.duration_s' m.json)
    # The residual window: tf + 4 periods of 2 pi sqrt(L / g) at the 1 m cable.
    window=$(awk -v tf="$tf" 'BEGIN { printf "%.9f", tf + 8 * 3.14159265358979 * sqrt(1 / 9.81) }')
    read -r tang rad < <(residual_fractions run.csv "$tf" "$window")
    want_tang=$(jq '.metrics.servo.residual_fraction_tangential_pct' m.json)
    want_rad=$(jq '.metrics.servo.residual_fraction_radial_pct' m.json)
    echo "simulated CSV: $tang % / $rad %; predicted: $want_tang % / $want_rad %"
    near "$tang" "$want_tang" 0.05 || fail "tangential residual $tang % vs predicted $want_tang %"
    near "$rad" "$want_rad" 0.05 || fail "radial residual $rad % vs predicted $want_rad %"
    # The issue's min_time targets, on the simulated run: <= 1 % and the joints within 0.1 deg.
    awk -v a="$tang" -v b="$rad" 'BEGIN { exit !(a <= 1 && b <= 1) }' || fail "residual above 1 %"
    last=$(tail -1 run.csv)
    slew=$(cut -d, -f5 <<<"$last"); luff=$(cut -d, -f6 <<<"$last")
    near "$slew" 40 0.1 || fail "slew ends at $slew deg"
    near "$luff" 35 0.1 || fail "luff ends at $luff deg"
    near "$slew" "$(jq '40 + .metrics.servo.final_joint_error.slew_deg' m.json)" 0.01 ||
      fail "slew end $slew deg differs from the predicted final error"
    ;;

  deterministic)
    # Same request, same result (apart from the wall time); --out - writes stdout.
    "$swingfree" optimize --request "$examples/paper_request.json" --out a.json 2>/dev/null
    "$swingfree" optimize --request "$examples/paper_request.json" --out - 2>/dev/null >b.json
    cmp <(jq -S 'del(.solver.wall_time_s)' a.json) <(jq -S 'del(.solver.wall_time_s)' b.json) ||
      fail "two runs of one request differ"
    ;;

  cancel)
    # A slow request (robust, 2 kHz samples); SIGINT cancels it and nothing is written.
    jq '.options += {"sample_hz": 2000, "max_duration": 8, "robust_cable_length": [0.9, 1.1]}' \
      "$examples/paper_request.json" >slow.json
    "$swingfree" optimize --request slow.json --out out.json --commands-csv out.csv \
      2>stderr.txt &
    pid=$!
    sleep 1
    kill -INT "$pid"
    rc=0
    wait "$pid" || rc=$?
    [[ $rc -eq 130 ]] || fail "exit code $rc after SIGINT (want 130); stderr: $(cat stderr.txt)"
    grep -q 'cancelled after' stderr.txt || fail "no cancel message: $(cat stderr.txt)"
    [[ -z $(ls) || $(ls) == $'slow.json\nstderr.txt' ]] || fail "files left: $(ls)"
    ;;

  infeasible)
    # The paper's case within 3.0 s: above its kinematic bound (40 deg at 13.5 deg/s, 2.96 s),
    # below the shortest plan that meets the tolerances (3.45 s). Exit code 3 names the missed
    # bound and the result, the shortest plan found, is still written, saying so.
    echo '{"start": {"slew": 0, "luff": 65, "hoist": 1}, "end": {"slew": 40, "luff": 35, "hoist": 1},
           "options": {"max_duration": 3.0}}' >req.json
    rc=0
    "$swingfree" optimize --request req.json --out out.json 2>stderr.txt || rc=$?
    [[ $rc -eq 3 ]] || fail "exit code $rc for an infeasible plan (want 3); stderr: $(cat stderr.txt)"
    grep -q 'tolerance missed: duration: .* > max_duration 3.000 s' stderr.txt ||
      fail "no violation: $(cat stderr.txt)"
    [[ $(jq '.solver.feasible' out.json) == false ]] || fail "result says feasible"
    jq -e '.solver.violations | map(startswith("duration")) | any' out.json >/dev/null ||
      fail "result lists no duration violation"
    jq -e '.duration_s > 3.0' out.json >/dev/null || fail "the plan written is not the one found"
    ;;

  bad_request)
    req() { echo "$1" >req.json; }
    base='"start": {"slew": 0, "luff": 65, "hoist": 1}, "end": {"slew": 40, "luff": 35, "hoist": 1}'
    req "{$base, \"speed\": 3}"
    expect_error_no_output "req.json: speed: unknown field 'speed'" optimize --request req.json --out out.json
    req '{"start": {"slew": 0, "luff": 95, "hoist": 1},
         "end": {"slew": 40, "luff": 35, "hoist": 1}}'
    expect_error_no_output "req.json: start.luff: must be in (0, 90) deg, got 95 deg" \
      optimize --request req.json --out out.json
    req '{"start": {"slew": 0, "luff": 65, "hoist": 1}, "end": {"slew": 0, "luff": 65, "hoist": 1}}'
    expect_error_no_output "req.json: end: equals start" optimize --request req.json --out out.json
    req "{$base, \"options\": {\"max_duration\": 2}}"
    expect_error_no_output "req.json: options.max_duration: 2.000 s is below" \
      optimize --request req.json --out out.json
    req "{$base, \"options\": {\"residual_tolerance_pct\": -1}}"
    expect_error_no_output "req.json: options.residual_tolerance_pct: must be > 0 %" \
      optimize --request req.json --out out.json
    req "{$base, \"objective\": \"fast\"}"
    expect_error_no_output "req.json: objective: must be one of \"residual\", \"min_time\"" \
      optimize --request req.json --out out.json
    req "{$base, \"model\": {\"geometry\": {\"boom_lenght\": 2}}}"
    expect_error_no_output "req.json: model.geometry.boom_lenght: unknown field" \
      optimize --request req.json --out out.json
    req '{"start": {"slew": 0, "luff": NaN'
    expect_error_no_output "req.json: start.luff: invalid JSON" optimize --request req.json --out out.json
    expect_error_no_output "--request: cannot open 'nope.json'" optimize --request nope.json --out out.json
    expect_error_no_output "--out: required option is missing" optimize --request req.json
    ;;

  *)
    fail "unknown scenario $scenario"
    ;;
esac
echo "PASS $scenario"
