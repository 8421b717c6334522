#!/usr/bin/env bash
# The seed paper's story as a diagnosis (docs/diagnosis.md, "Worked example"): five maneuvers are
# flown on the servo model (the "real" crane, with 0.02 deg swing noise and 0.01 deg encoder
# quantization added), diagnosed against the ideal-actuator model, and the paper's maneuver is
# re-optimized on the calibrated model and flown on the servo model again.
# Usage: scripts/diagnosis_paper_example.sh [build-dir] [out-dir]
set -euo pipefail
build=${1:-build}
out=${2:-diagnosis-example}
sf="$build/clients/cli/swingfree"
mkdir -p "$out"

# Maneuvers: slew and luff bang-coast-bang moves (tp1, tp2, tf in s; dist in deg) and starts.
specs=(
  '{"slew": {"tp1": 1.73, "tp2": 2.58, "tf": 4.66, "dist": 40.0}, "luff": {"tp1": 1.59, "tp2": 1.28, "tf": 3.47, "dist": -30.0}}'
  '{"slew": {"tp1": 0.8, "tp2": 0.8, "tf": 3.2, "dist": -35.0}, "luff": {"tp1": 0.6, "tp2": 0.9, "tf": 2.8, "dist": 12.0}}'
  '{"slew": {"tp1": 1.0, "tp2": 1.2, "tf": 4.0, "dist": 50.0}}'
  '{"slew": {"tp1": 0.7, "tp2": 1.0, "tf": 2.9, "dist": 30.0}, "luff": {"tp1": 1.0, "tp2": 1.0, "tf": 3.5, "dist": -15.0}}'
  '{"slew": {"tp1": 1.2, "tp2": 0.9, "tf": 3.8, "dist": -45.0}, "luff": {"tp1": 0.8, "tp2": 0.8, "tf": 3.0, "dist": 20.0}}'
)
starts=("0,65,1.0" "20,40,1.1" "-20,50,0.9" "10,60,1.2" "30,35,1.0")

runs=()
for i in "${!specs[@]}"; do
  echo "${specs[$i]}" > "$out/bcb$i.json"
  "$sf" simulate --model paper-servo --bcb "$out/bcb$i.json" --start="${starts[$i]}" \
      --out "$out/clean$i.csv"
  # Measurement: joints quantized to 0.01 deg (hoist 0.1 mm), Gaussian noise of 0.02 deg on the
  # swing (Box-Muller, seeded).
  awk -F, -v OFS=, -v seed=$((17 + i)) 'BEGIN { srand(seed) }
    function gauss() { return sqrt(-2 * log(1 - rand())) * cos(6.283185307179586 * rand()) }
    function q(v, s) { return s * int(v / s + (v < 0 ? -0.5 : 0.5)) }
    NR == 1 { print; next }
    { $5 = q($5, 0.01); $6 = q($6, 0.01); $7 = q($7, 0.0001);
      $8 = $8 + 0.02 * gauss(); $9 = $9 + 0.02 * gauss(); print }' \
      "$out/clean$i.csv" > "$out/run$i.csv"
  runs+=("$out/run$i.csv")
done

# Diagnose against ideal actuators: four runs to fit (leave-one-out among them) and the paper's
# own maneuver held back.
"$sf" diagnose --model paper-ideal --runs "${runs[@]:1}" --holdout "${runs[0]}" \
    --report "$out/report.json" --calibrated-model "$out/calibrated.json" --html "$out/report.html"

# Re-optimize the paper's maneuver (Method 2, 4.7 s) on the ideal and on the calibrated model,
# and fly both on the servo model.
for nominal in ideal calibrated; do
  if [ "$nominal" = ideal ]; then model='"paper-ideal"'; else model=$(cat "$out/calibrated.json"); fi
  cat > "$out/request_$nominal.json" <<JSON
{"start": {"slew": 0, "luff": 65, "hoist": 1.0}, "end": {"slew": 40, "luff": 35, "hoist": 1.0},
 "model": $model, "objective": "residual",
 "options": {"saturation": "allowed", "max_duration": 4.7, "sample_hz": 100}}
JSON
  "$sf" optimize --request "$out/request_$nominal.json" --out "$out/maneuver_$nominal.json" \
      --commands-csv "$out/commands_$nominal.csv" 2> /dev/null
  "$sf" simulate --model paper-servo --commands "$out/commands_$nominal.csv" --start=0,65,1.0 \
      --out "$out/flown_$nominal.csv"
  # Residual fraction: largest |swing| after the command ends over the largest before, per
  # component.
  awk -F, -v name="$nominal" 'NR == 1 { next }
    { t = $1; if ($2 != 0 || $3 != 0) tf = t; row[NR] = t; e1[NR] = $8; e2[NR] = $9 }
    END { for (k in row) { a = e1[k] < 0 ? -e1[k] : e1[k]; b = e2[k] < 0 ? -e2[k] : e2[k];
            if (row[k] <= tf) { if (a > p1) p1 = a; if (b > p2) p2 = b }
            else { if (a > r1) r1 = a; if (b > r2) r2 = b } }
          printf "optimized on %s, flown on the servo model: residual %.1f %% tangential, %.1f %% radial (tf %.2f s)\n",
                 name, 100 * r1 / p1, 100 * r2 / p2, tf }' "$out/flown_$nominal.csv"
done
