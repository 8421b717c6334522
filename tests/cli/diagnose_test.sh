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
    # The calibrated model is the nominal one plus the slew's delay, fitted to the truth's 0.2 s.
    # The runs are noise-free and from the same simulator, so the fit's loss vanishes at 0.2 s
    # and is smooth around it: the polish lands far inside its stopping rule (within 1e-8 s).
    [[ "$(jq -c '[.effects | paths(numbers) | join(".")]' calibrated.json)" \
        == '["drive.slew.transport_delay"]' ]] || fail "calibrated effects: $(jq -c .effects calibrated.json)"
    delay=$(jq '.effects.drive.slew.transport_delay' calibrated.json)
    near "$delay" 0.2 1e-8 || fail "calibrated transport_delay $delay, truth 0.2"
    grep -q "<svg" report.html || fail "html has no plot"
    # The HTML's held-out run is run2.csv, against the model its split fitted on the other two
    # runs: five channel panels, each with measured, nominal and calibrated signals.
    grep -q '<h2 id="heldout-run">Held-out run run2.csv</h2>' report.html \
        || fail "html names no held-out run2.csv"
    grep -q "fitted on the 2 other runs, without run2.csv" report.html \
        || fail "html does not say what the held-out model was fitted on"
    heldout_svg=$(awk '/id="heldout-run"/ { on = 1 } on && /<\/svg>/ { print; exit } on' \
                      report.html)
    for series in measured nominal calibrated; do
      [[ $(grep -c ">$series</text>" <<< "$heldout_svg") == 5 ]] \
          || fail "held-out plot lacks $series in some of its 5 panels"
    done
    # Its RMS errors per channel: the nominal model misses the delayed slew by degrees, the model
    # fitted without run2 (the same simulator, the delay found to 1e-8 s) by the CSV's rounding.
    row() { grep -o "<tr><td>$1</td><td>[^<]* deg</td><td>[^<]* deg</td></tr>" report.html \
                | sed -E 's/<[^>]*>/ /g; s/deg//g'; }
    read -r _ nominal_slew calibrated_slew <<< "$(row slew)"
    read -r _ nominal_swing calibrated_swing <<< "$(row swing_tangential)"
    awk -v n="$nominal_slew" -v c="$calibrated_slew" 'BEGIN { exit !(n > 0.5 && c < 1e-3) }' \
        || fail "held-out slew RMS: nominal $nominal_slew, calibrated $calibrated_slew"
    awk -v n="$nominal_swing" -v c="$calibrated_swing" 'BEGIN { exit !(n > 0.1 && c < 1e-3) }' \
        || fail "held-out swing RMS: nominal $nominal_swing, calibrated $calibrated_swing"
    # The localization table: 7 stage x channel rows of 4 phases each, the slew actuator's cells
    # holding most of the nominal gap (the summary's "gap lies in the slew actuator").
    nominal_map=$(awk '/Localization of the gap: nominal model/ { on = 1 }
                       on; on && /<\/table>/ { exit }' report.html)
    [[ $(grep -c '^<tr><td>' <<< "$nominal_map") == 7 ]] || fail "localization table rows"
    slew_pct=$(grep -o '<tr><td>actuator</td><td>slew</td>.*' <<< "$nominal_map" \
                 | grep -o '[0-9.]* %' | awk '{ s += $1 } END { print s }')
    awk -v s="$slew_pct" 'BEGIN { exit !(s > 50) }' || fail "slew actuator share $slew_pct %"
    # The calibrated model simulates the held-out run like the truth: every row, every column.
    # Two things separate them: the CSVs' 9 significant digits (allowed: five units of the ninth
    # digit of each column's largest value), and the fitted delay's error, up to the 1e-8 s
    # asserted above, which moves a joint or swing column by at most its fastest rate times that
    # (allowed too).
    "$swingfree" simulate --model calibrated.json --bcb bcb2.json --start=20,45,1.0 --out again.csv
    [[ $(wc -l < again.csv) == $(wc -l < run2.csv) ]] || fail "calibrated run has another length"
    paste -d, run2.csv again.csv | awk -F, -v delay_tol_s=1e-8 '
      NR == 1 { for (i = 1; i <= 9; i++) name[i] = $i; next }
      { for (i = 1; i <= 9; i++) {
          d = $i - $(i + 9); if (d < 0) d = -d; if (d > diff[i]) diff[i] = d
          v = $i < 0 ? -$i : $i; if (v > big[i]) big[i] = v
          if (NR > 2 && $1 > last[1]) {
            r = ($i - last[i]) / ($1 - last[1]); if (r < 0) r = -r; if (r > rate[i]) rate[i] = r } }
        for (i = 1; i <= 9; i++) last[i] = $i }
      END { bad = 0
            for (i = 1; i <= 9; i++) {
              digits = big[i] > 0 ? 5 * 10 ^ (int(log(big[i]) / log(10) + 100) - 100 - 8) : 0
              tol = digits + (i >= 5 ? rate[i] * delay_tol_s : 0)
              printf "%s: max difference %.3g (largest value %.3g, fastest rate %.3g/s, allowed %.3g)\n", name[i], diff[i], big[i], rate[i], tol
              if (diff[i] > tol) bad = 1 }
            exit bad }' || fail "calibrated run differs from the truth"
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
