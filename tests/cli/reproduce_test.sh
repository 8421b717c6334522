#!/usr/bin/env bash
# Regression test of `swingfree reproduce`: the seed paper's 2x2 experiment, its figures pinned
# with tolerances (the issue's findings and the documented duration windows), and its outputs.
#   reproduce_test.sh PATH/TO/swingfree
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

swingfree=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$swingfree" reproduce --out-dir out >stdout.txt 2>stderr.txt
cat stdout.txt

# case ID JQ-CONDITION MESSAGE: the condition holds on that case of reproduce.json.
check() {
  jq -e --arg id "$1" ".cases[] | select(.id == \$id) | $2" out/reproduce.json >/dev/null ||
    fail "$1: $3 ($(jq -c --arg id "$1" '.cases[] | select(.id == $id) |
      {duration_s, t: .metrics_servo.residual_fraction_tangential_pct,
       r: .metrics_servo.residual_fraction_radial_pct}' out/reproduce.json))"
}
t='.metrics_servo.residual_fraction_tangential_pct'
r='.metrics_servo.residual_fraction_radial_pct'

# The paper's failure: Method 2 optimized on ideal actuators saturates the servo and swings.
check method2_ideal "([$t, $r] | max) >= 10" "residual below 10 % on both components"
check method2_ideal ".metrics_servo.saturated.slew" "the servo did not saturate"
check method2_ideal ".metrics_model | ([.residual_fraction_tangential_pct,
  .residual_fraction_radial_pct] | max) <= 1" "not swing-free on the ideal model"
# Optimized on the servo model: swing-free on it.
check method2_servo "$t <= 1 and $r <= 1" "residual above 1 %"
# Method 1 is swing-free either way and never saturates.
for id in method1_ideal method1_servo; do
  check "$id" "$t <= 2 and $r <= 2" "residual above 2 %"
  check "$id" "(.metrics_servo.saturated | [.slew, .luff] | any) | not" "saturated"
done
# Durations within the windows docs/reproduction.md states for the 5.9 s and 4.7 s bounds.
for id in method1_ideal method1_servo; do
  check "$id" ".duration_s >= 5.65 and .duration_s <= 5.9" "duration outside [5.65, 5.9] s"
done
for id in method2_ideal method2_servo; do
  check "$id" ".duration_s >= 4.3 and .duration_s <= 4.7" "duration outside [4.3, 4.7] s"
done
# The paper's values are printed beside ours, with their table numbers.
for text in 'Method 2, optimized on ideal actuators' '75.20' '35.70' '1.25' '0.96' '1.56' \
  '| 6, 7 |' '| 4, 5 |' '3.19 / 1.93 / 5.88' '1.73 / 2.58 / 4.66'; do
  grep -qF -- "$text" stdout.txt || fail "stdout lacks '$text'"
done
# The report, its four figures (valid SVG with polylines) and its explanation of differences.
for n in 5 6 7 8; do
  f=$(ls out/fig${n}_*.svg) || fail "no figure $n"
  xmllint --noout "$f" || fail "$f is not valid XML"
  [[ $(grep -c '<polyline' "$f") -eq 6 ]] || fail "$f: want 6 curves"
  grep -qF "($(basename "$f"))" out/report.md || fail "report.md does not show $f"
done
for text in '## Where and why the figures differ' 'Servo reading' 'max_duration 5.9 s' \
  'Tables 4-7' 'Table 6'; do
  grep -qF -- "$text" out/report.md || fail "report.md lacks '$text'"
done
echo PASS
