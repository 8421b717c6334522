#!/usr/bin/env bash
# The withheld-effect confusion matrix over the whole effect library (docs/diagnosis.md): for
# every effect, TRIALS seeded trials of RUNS synthetic runs with that effect on, diagnosed against
# the nominal model without it; plus TRIALS runs sets with no effect at all.
# Usage: scripts/confusion_matrix.sh [build-dir] [trials] [nominal: servo|ideal] [runs] [seed]
set -euo pipefail
build=${1:-build}
trials=${2:-3}
nominal=${3:-servo}
runs=${4:-4}
seed=${5:-1}
cmake --build "$build" --target diagnosis_confusion > /dev/null
exec "$build/tests/unit/diagnose/diagnosis_confusion" --nominal "$nominal" --trials "$trials" \
    --runs "$runs" --seed "$seed"
