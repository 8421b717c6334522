#!/usr/bin/env bash
# The closed-loop table of docs/diagnosis.md: per case (single effects of each stage on the servo
# crane, and the servo crane against the ideal-actuator model), runs of the independent engine
# diagnosed against the nominal model, a maneuver optimized on the nominal and on the calibrated
# model, both flown on the engine with the effect: residual swing and held joint error.
# Usage: scripts/closed_loop.sh [build-dir] [case-name-substring]
set -euo pipefail
build=${1:-build}
cmake --build "$build" --target diagnosis_closed_loop > /dev/null
exec "$build/tests/unit/diagnose/diagnosis_closed_loop" "${2:-}"
