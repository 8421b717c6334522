#!/usr/bin/env bash
# End-to-end tests of `swingfree diagnose`, one scenario per CTest entry:
#   diagnose_test.sh SCENARIO PATH/TO/swingfree
# Runs are simulated with `swingfree simulate` on a model whose slew lags its command by 0.2 s
# (effects.drive.slew.transport_delay) and diagnosed against the plain servo model.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

scenario=$1
swingfree=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

make_runs() {
  echo '{"preset": "paper-servo", "effects": {"drive": {"slew": {"transport_delay": 0.2}}}}' > truth.json
  local i=0
  for spec in '{"slew": {"tp1": 1.0, "tp2": 1.0, "tf": 3.5, "dist": 30}}' \
              '{"slew": {"tp1": 0.8, "tp2": 1.2, "tf": 3.0, "dist": -25}, "luff": {"tp1": 0.8, "tp2": 0.8, "tf": 3.0, "dist": 10}}' \
              '{"slew": {"tp1": 1.2, "tp2": 0.9, "tf": 4.0, "dist": 40}}'; do
    echo "$spec" > "bcb$i.json"
    "$swingfree" simulate --model truth.json --bcb "bcb$i.json" --start="$((10 * i)),45,1.0" --out "run$i.csv"
    i=$((i + 1))
  done
}

case $scenario in
  help)
    "$swingfree" diagnose --help | grep -q -- "--holdout" || fail "help lacks --holdout"
    ;;
  transport_delay)
    make_runs
    "$swingfree" diagnose --model paper-servo --runs run0.csv run1.csv --holdout run2.csv \
        --report report.json --calibrated-model calibrated.json --html report.html > summary.txt
    grep -q "gap lies in the slew actuator" summary.txt || fail "summary: $(cat summary.txt)"
    grep -q '"effects": \[' report.json || fail "report lacks verdict.effects"
    effect=$(tr -d ' \n' < report.json | grep -o '"effects":\["[a-z_]*"' | head -1)
    [[ $effect == '"effects":["transport_delay"' ]] || fail "verdict $effect"
    grep -q '"mode": "explicit"' report.json || fail "holdout mode"
    grep -q '"transport_delay": 0.2' calibrated.json || grep -q '"transport_delay": 0.19' calibrated.json \
        || fail "calibrated model: $(cat calibrated.json)"
    grep -q "<svg" report.html || fail "html has no plot"
    # The calibrated model simulates like the truth.
    "$swingfree" simulate --model calibrated.json --bcb bcb2.json --start=20,45,1.0 --out again.csv
    last_truth=$(tail -1 run2.csv | cut -d, -f8)
    last_again=$(tail -1 again.csv | cut -d, -f8)
    near "$last_truth" "$last_again" 0.02 || fail "calibrated swing $last_again vs $last_truth"
    ;;
  bad_input)
    make_runs
    expect_error "held-out scoring needs at least two runs" diagnose --model paper-servo \
        --runs run0.csv --report r.json
    head -3 run0.csv > short.csv
    expect_error "short.csv: " diagnose --model paper-servo --runs run0.csv short.csv --report r.json
    awk -F, -v OFS=, 'NR > 1 { $2 = 0; $3 = 0; $4 = 0 } { print }' run0.csv > zero.csv
    expect_error "no command" diagnose --model paper-servo --runs run0.csv zero.csv --report r.json
    awk -F, -v OFS=, 'NR == 10 { $1 = $1 + 0.004 } { print }' run0.csv > jitter.csv
    expect_error "jitter.csv: line 10, column t" diagnose --model paper-servo --runs run0.csv \
        jitter.csv --report r.json
    cut -d, -f1-8 run0.csv > missing.csv
    expect_error "missing.csv" diagnose --model paper-servo --runs run0.csv missing.csv --report r.json
    expect_error "--runs" diagnose --model paper-servo --runs --report r.json
    [[ ! -e r.json ]] || fail "a report was written on bad input"
    ;;
  *) fail "unknown scenario $scenario" ;;
esac
echo "ok: $scenario"
