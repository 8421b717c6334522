#!/usr/bin/env bash
# End-to-end tests of `swingfree simulate`, one scenario per CTest entry:
#   simulate_test.sh SCENARIO PATH/TO/swingfree FIXTURE_DIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

scenario=$1
swingfree=$2
fixtures=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

readonly header='t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,swing_tangential,swing_radial'

# max_abs_diff a.csv b.csv: largest absolute difference over all cells (same shape required).
max_abs_diff() {
  [[ $(wc -l <"$1") -eq $(wc -l <"$2") ]] || fail "row counts differ: $1 $2"
  paste -d, "$1" "$2" | tail -n +2 | awk -F, '{
      n = NF / 2
      for (i = 1; i <= n; i++) { d = $i - $(i + n); if (d < 0) d = -d; if (d > m) m = d }
    } END { printf "%.3g\n", m }'
}

# column FILE NAME ROW: one cell by header name; ROW "last" or a 1-based data row.
cell() {
  awk -F, -v name="$2" -v row="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
      { last = $c; if (row != "last" && NR - 1 == row) { print $c; exit } }
      END { if (row == "last") print last }' "$1"
}

write_paper_bcb() {
  cat >bcb.json <<'JSON'
{"slew": {"tp1": 1.73, "tp2": 2.58, "tf": 4.66, "dist": 40.0},
 "luff": {"tp1": 1.59, "tp2": 1.28, "tf": 3.47, "dist": -30.0}}
JSON
}

write_commands() {
  # 10 deg/s slew for 1 s (ramps of 0.1 s), a luff and a hoist ramp.
  cat >cmd.csv <<'CSV'
t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate
0,0,0,0
0.1,10,-2,0.01
1.0,10,-2,0.01
1.1,0,0,0
CSV
}

case $scenario in
  help)
    "$swingfree" --help | grep -q '^  simulate ' || fail "--help lists no simulate"
    "$swingfree" simulate --help >help.txt
    for word in --model --commands --bcb --start --duration --sample-hz --out deg/s 'default 100'; do
      grep -qF -- "$word" help.txt || fail "simulate --help lacks $word"
    done
    expect_error "unknown command 'simulat'" simulat
    ;;

  preset)
    write_commands
    "$swingfree" simulate --model paper-ideal --commands cmd.csv --start 0,45,1.0 --duration 2 \
      --out run.csv
    [[ $(head -1 run.csv) == "$header" ]] || fail "header: $(head -1 run.csv)"
    [[ $(wc -l <run.csv) -eq 202 ]] || fail "want 201 samples at 100 Hz over 2 s"
    # Ideal actuators: the joints move by the integral of the commands (trapezoids).
    near "$(cell run.csv slew last)" 10 1e-6 || fail "slew end $(cell run.csv slew last)"
    near "$(cell run.csv luff last)" 43 1e-6 || fail "luff end $(cell run.csv luff last)"
    near "$(cell run.csv hoist last)" 1.01 1e-9 || fail "hoist end $(cell run.csv hoist last)"
    near "$(cell run.csv cmd_slew_rate 6)" 5 1e-9 || fail "interpolated rate at t = 0.05"
    ;;

  model_file)
    # The issue's model JSON, every field spelled out, is the paper-servo preset.
    cp "$fixtures/paper_servo_model.json" model.json
    write_paper_bcb
    "$swingfree" simulate --model model.json --bcb bcb.json --start 0,65,1 --out a.csv
    "$swingfree" simulate --model paper-servo --bcb bcb.json --start 0,65,1 --out b.csv
    cmp a.csv b.csv || fail "model file differs from the preset"
    # A changed field changes the run.
    echo '{"geometry": {"cable_length": 1.0, "boom_length": 2.0}}' >short_boom.json
    "$swingfree" simulate --model short_boom.json --bcb bcb.json --start 0,65,1 --out c.csv
    ! cmp -s a.csv c.csv || fail "boom length had no effect"
    ;;

  negative_start)
    write_paper_bcb
    "$swingfree" simulate --bcb bcb.json --start=-15,48,1.15 --out a.csv
    "$swingfree" simulate --bcb bcb.json --start -15,48,1.15 --out b.csv
    cmp a.csv b.csv || fail "the two spellings differ"
    [[ $(sed -n 2p a.csv) == "0,0,0,0,-15,48,1.15,0,0" ]] || fail "first row $(sed -n 2p a.csv)"
    ;;

  bcb)
    write_paper_bcb
    "$swingfree" simulate --model paper-ideal --bcb bcb.json --start 0,65,1 --out run.csv
    # Default duration: end of the commands + 4 periods of 2 pi sqrt(1 / 9.81) = 12.684 s.
    near "$(cell run.csv t last)" 12.68 1e-9 || fail "last sample $(cell run.csv t last)"
    near "$(cell run.csv slew last)" 40 1e-6 || fail "slew end $(cell run.csv slew last)"
    near "$(cell run.csv luff last)" 35 1e-6 || fail "luff end $(cell run.csv luff last)"
    # Coast rate of the slew (t = 1.9 s): dist / (tf - tp1/2 - tp2/2) = 40 / 2.505 deg/s.
    near "$(cell run.csv cmd_slew_rate 191)" 15.968064 1e-5 || fail "slew peak rate"
    "$swingfree" simulate --model paper-ideal --bcb bcb.json --start 0,65,1 --out - >stdout.csv
    cmp run.csv stdout.csv || fail "--out - differs from the file"
    ;;

  reproduce)
    # A run's command columns, fed back as --commands, reproduce the run. The BCB knots lie on
    # the 100 Hz grid, where linear interpolation of the sampled rates is exact.
    cat >bcb.json <<'JSON'
{"slew": {"tp1": 1.2, "tp2": 1.5, "tf": 4.5, "dist": 40},
 "luff": {"tp1": 1.0, "tp2": 1.0, "tf": 3.0, "dist": -30},
 "hoist": {"tp1": 0.5, "tp2": 0.5, "tf": 2.0, "dist": -0.1}}
JSON
    "$swingfree" simulate --bcb bcb.json --start 10,60,1.1 --duration 8 --out run.csv
    cut -d, -f1-4 run.csv >cmd.csv
    "$swingfree" simulate --commands cmd.csv --start 10,60,1.1 --duration 8 --out again.csv
    d=$(max_abs_diff run.csv again.csv)
    near "$d" 0 1e-6 || fail "replayed run differs by $d"
    # The full run log is also a valid command file (extra columns ignored).
    "$swingfree" simulate --commands run.csv --start 10,60,1.1 --duration 8 --out again2.csv
    cmp again.csv again2.csv || fail "full run log as commands differs"
    echo "max difference $d"
    ;;

  bad_csv)
    printf 't,cmd_slew_rate,cmd_hoist_rate\n0,0,0\n' >missing.csv
    expect_error "missing.csv: line 1: missing column 'cmd_luff_rate'" \
      simulate --commands missing.csv --start 0,45,1 --out out.csv
    printf 't,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n0,0,0,0\n0.5,1,fast,0\n' >word.csv
    expect_error "word.csv: line 3, column cmd_luff_rate: expected a number, got 'fast'" \
      simulate --commands word.csv --start 0,45,1 --out out.csv
    printf 't,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n0,0,0,0\n0.5,1,1,0\n0.4,1,1,0\n' >time.csv
    expect_error "time.csv: line 4, column t: time must increase from row to row" \
      simulate --commands time.csv --start 0,45,1 --out out.csv
    printf 't,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n0,0,0,0\n0.5,NaN,1,0\n' >nan.csv
    expect_error "nan.csv: line 3, column cmd_slew_rate: expected a finite number, got 'NaN'" \
      simulate --commands nan.csv --start 0,45,1 --out out.csv
    printf 't,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n0,0,0\n' >cells.csv
    expect_error "cells.csv: line 2: 3 cells, expected 4" \
      simulate --commands cells.csv --start 0,45,1 --out out.csv
    : >empty.csv
    expect_error "empty.csv: line 1: empty command file" \
      simulate --commands empty.csv --start 0,45,1 --out out.csv
    [[ ! -e out.csv ]] || fail "a failed run left an output file"
    ;;

  bad_model)
    write_paper_bcb
    echo '{"actuators": {"slew": {"kmm": 145}}}' >typo.json
    expect_error "typo.json: actuators.slew.kmm: unknown field 'kmm'" \
      simulate --model typo.json --bcb bcb.json --start 0,45,1 --out out.csv
    echo '{"geometry": {"cable_length": 0}}' >cable.json
    expect_error "cable.json: geometry.cable_length: must be > 0 m, got 0 m" \
      simulate --model cable.json --bcb bcb.json --start 0,45,1 --out out.csv
    echo '{"geometry": {"gravity": NaN}}' >nan.json
    expect_error "nan.json: geometry.gravity: invalid JSON at line 1" \
      simulate --model nan.json --bcb bcb.json --start 0,45,1 --out out.csv
    expect_error "--model: 'paper' is neither a preset (paper-servo, paper-ideal)" \
      simulate --model paper --bcb bcb.json --start 0,45,1 --out out.csv
    echo '{"luff": {"tp1": 1, "tp2": 3, "tf": 3.5, "dist": 4}}' >coast.json
    expect_error "coast.json: luff.tp2: tp1 + tp2 = 4 s exceeds tf = 3.5 s" \
      simulate --bcb coast.json --start 0,45,1 --out out.csv
    [[ ! -e out.csv ]] || fail "a failed run left an output file"
    ;;

  bad_start)
    write_paper_bcb
    expect_error "--start.luff: must be in (0, 90) deg, got 95 deg" \
      simulate --bcb bcb.json --start 0,95,1 --out out.csv
    expect_error "--start.hoist: must be > 0 m, got 0 m" \
      simulate --bcb bcb.json --start=-15,45,0 --out out.csv
    expect_error "--start: expected 3 comma-separated numbers, got 2" \
      simulate --bcb bcb.json --start 0,45 --out out.csv
    expect_error "--start: expected a number, got 'x'" \
      simulate --bcb bcb.json --start 0,x,1 --out out.csv
    echo '{"hoist": {"tp1": 0.5, "tp2": 0.5, "tf": 2, "dist": -1.5}}' >hoist.json
    expect_error "--bcb: the hoist commands shorten the cable from 1 m to -0.5 m at t = 2 s" \
      simulate --bcb hoist.json --start 0,45,1 --out out.csv
    [[ ! -e out.csv ]] || fail "a failed run left an output file"
    ;;

  usage)
    write_paper_bcb
    expect_error "--out: required option is missing" simulate --bcb bcb.json --start 0,45,1
    expect_error "--bogus: unknown option" simulate --bogus 1 --bcb bcb.json --start 0,45,1 --out o.csv
    expect_error "one of --commands FILE or --bcb FILE is required" simulate --start 0,45,1 --out o.csv
    expect_error "give either --commands or --bcb, not both" \
      simulate --bcb bcb.json --commands bcb.json --start 0,45,1 --out o.csv
    expect_error "--duration: must be > 0" simulate --bcb bcb.json --start 0,45,1 --duration=-1 --out o.csv
    expect_error "--sample-hz: expected a number" simulate --bcb bcb.json --start 0,45,1 --sample-hz fast --out o.csv
    expect_error "--out: cannot create 'no/such/dir/o.csv'" simulate --bcb bcb.json --start 0,45,1 --out no/such/dir/o.csv
    expect_error "--start: needs a value" simulate --bcb bcb.json --start
    ;;

  *)
    fail "unknown scenario $scenario"
    ;;
esac
echo "PASS $scenario"
