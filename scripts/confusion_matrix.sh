#!/usr/bin/env bash
# The confusion matrix of the diagnosis on the independent engine's runs (docs/diagnosis.md): TRIALS
# seeded draws of every case (each library effect on every axis it acts on, pairs, a nominal model
# without speed limits, an elastic boom tip and a hook pendulum outside the library, clean data),
# RUNS runs each, diagnosed against the nominal model; an effect x axis table and the totals.
# Usage: scripts/confusion_matrix.sh [build-dir] [trials] [nominal: servo|ideal] [runs] [seed]
set -euo pipefail
build=${1:-build}
trials=${2:-1}
nominal=${3:-servo}
runs=${4:-4}
seed=${5:-1}
cmake --build "$build" --target diagnosis_confusion > /dev/null
exec "$build/tests/unit/diagnose/diagnosis_confusion" --nominal "$nominal" --trials "$trials" \
    --runs "$runs" --seed "$seed"
