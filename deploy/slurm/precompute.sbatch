#!/usr/bin/env bash
# One shard of a maneuver grid per Slurm array task:
#   sbatch --array=0-$((N-1)) deploy/slurm/precompute.sbatch GRID OUT_DIR
# Task I of the N in the array writes OUT_DIR/shard-I-of-N.db (N is SLURM_ARRAY_TASK_COUNT).
# The swingfree binary comes from SWINGFREE_BIN (a folder) or else PATH; SWINGFREE_SOLVER picks
# the solver (default: swingfree's default). A task cancelled or preempted and requeued
# (`scontrol requeue`) resumes: maneuvers already in its shard database are skipped.
# Merge the shards afterwards with merge.sbatch (--dependency=afterok:JOBID).
#SBATCH --job-name=swingfree-precompute
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

fail() { echo "precompute.sbatch: error: $*" >&2; exit 2; }

[[ $# -eq 2 ]] || fail "usage: sbatch --array=0-\$((N-1)) precompute.sbatch GRID OUT_DIR"
grid=$1
out_dir=$2
[[ -f "$grid" ]] || fail "GRID: no such file: $grid"
[[ -n "${SLURM_ARRAY_TASK_ID:-}" && -n "${SLURM_ARRAY_TASK_COUNT:-}" ]] ||
  fail "not a job array task: submit with sbatch --array=0-\$((N-1))"
count=$SLURM_ARRAY_TASK_COUNT
# Shard indices must be 0..N-1: an array with gaps or a step would leave shards uncomputed.
index=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))
((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1 == count)) ||
  fail "the array must be contiguous, e.g. --array=0-$((count - 1)) (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX} with $count tasks)"

swingfree=${SWINGFREE_BIN:+$SWINGFREE_BIN/}swingfree
command -v "$swingfree" >/dev/null || fail "no swingfree binary (set SWINGFREE_BIN to its folder or put it on PATH)"
mkdir -p "$out_dir"

solver=()
[[ -n "${SWINGFREE_SOLVER:-}" ]] && solver=(--solver "$SWINGFREE_SOLVER")
echo "precompute.sbatch: task $SLURM_ARRAY_TASK_ID (restart ${SLURM_RESTART_COUNT:-0}) -> shard $index/$count" >&2
# exec: Slurm's SIGTERM on cancel or preemption reaches swingfree, which stops cleanly.
exec "$swingfree" precompute --grid "$grid" --db "$out_dir/shard-$index-of-$count.db" \
  --shard "$index/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" "${solver[@]}"
