#!/usr/bin/env bash
# Merges the shard databases precompute.sbatch wrote into one maneuver database:
#   sbatch --dependency=afterok:JOBID deploy/slurm/merge.sbatch OUT_DIR DB
# Refuses to run unless OUT_DIR holds shard-I-of-N.db for every I of one N. The swingfree
# binary comes from SWINGFREE_BIN (a folder) or else PATH. Re-running it is harmless: the merge
# is idempotent and all-or-nothing.
#SBATCH --job-name=swingfree-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

fail() { echo "merge.sbatch: error: $*" >&2; exit 2; }

[[ $# -eq 2 ]] || fail "usage: sbatch --dependency=afterok:JOBID merge.sbatch OUT_DIR DB"
out_dir=$1
db=$2
[[ -d "$out_dir" ]] || fail "OUT_DIR: no such folder: $out_dir"

shopt -s nullglob
shards=("$out_dir"/shard-*-of-*.db)
((${#shards[@]} > 0)) || fail "no shard-I-of-N.db in $out_dir"
count=${shards[0]##*-of-}
count=${count%.db}
[[ "$count" =~ ^[0-9]+$ ]] || fail "cannot read N from ${shards[0]}"
((${#shards[@]} == count)) ||
  fail "$out_dir holds ${#shards[@]} shard files, expected shard-0..$((count - 1))-of-$count.db"
for ((i = 0; i < count; ++i)); do
  [[ -f "$out_dir/shard-$i-of-$count.db" ]] || fail "missing $out_dir/shard-$i-of-$count.db"
done

swingfree=${SWINGFREE_BIN:+$SWINGFREE_BIN/}swingfree
command -v "$swingfree" >/dev/null || fail "no swingfree binary (set SWINGFREE_BIN to its folder or put it on PATH)"
exec "$swingfree" merge --into "$db" "${shards[@]}"
