#!/usr/bin/env bash
# The Slurm deployment end to end on a real Slurm started here (slurm_lib.sh): a grid of 40
# maneuvers precomputed by deploy/slurm/precompute.sbatch as a 4-task job array, one task
# cancelled midway and requeued (it must resume, not restart), the shards merged by
# deploy/slurm/merge.sbatch as a dependent job, the result compared byte for byte with a
# single-process precompute of the same grid, then served: every grid request a 200 cache hit.
# Usage: slurm_test.sh SWINGFREE_BIN SERVER_BIN DEPLOY_DIR
set -euo pipefail
CLI_BIN=$1
SERVER_BIN=$2
DEPLOY_DIR=$3
HERE=$(dirname "$0")
source "$HERE/lib.sh"
SLURM_WORK=$WORK
source "$HERE/slurm_lib.sh"
trap 'slurm_stop; cleanup' EXIT

fail() {
  echo "FAIL: $*" >&2
  slurm_logs
  for f in "$WORK"/task-*.log "$WORK/merge.log" "$WORK/server.err"; do
    [[ -f "$f" ]] && { echo "--- $f" >&2; tail -8 "$f" >&2; }
  done
  [[ -n "${merge_job:-}" ]] && scontrol -o show job "$merge_job" >&2
  exit 1
}

if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: a private Slurm needs root (munged runs as the munge user, slurmd launches jobs)"
  exit 77
fi
for tool in slurmctld slurmd munged mungekey sbatch scontrol setpriv sqlite3 python3; do
  command -v "$tool" >/dev/null || fail "$tool is missing (deploy/install-deps.sh installs it)"
done

SHARDS=4
SLEWS=(10 20 30 40 50)
LUFFS=(30 40 50 60)
# Two option sets; each maneuver simulates 10,000 s (a quarter of a second of work or so, by the
# machine: 700 s had become 25 ms, too short to catch a task midway), so a task's share of about
# 10 takes a few seconds: long enough to be cancelled midway.
OPTIONS=('{"simulated_duration":10000}' '{"max_duration":4,"simulated_duration":10000}')
GRID_SIZE=$((${#SLEWS[@]} * ${#LUFFS[@]} * ${#OPTIONS[@]}))

write_grid() {
  local slews luffs options
  slews=$(IFS=,; echo "${SLEWS[*]}")
  luffs=$(IFS=,; echo "${LUFFS[*]}")
  options=$(IFS=,; echo "${OPTIONS[*]}")
  printf '{"start":{"slew":0,"luff":45,"hoist":1},"end":{"slew":[%s],"luff":[%s],"hoist":1},"model":"paper-ideal","options":[%s]}\n' \
    "$slews" "$luffs" "$options" > "$WORK/grid.json"
}

# Every request of the grid, one per line, spelled as a client would.
grid_requests() {
  local slew luff options
  for slew in "${SLEWS[@]}"; do
    for luff in "${LUFFS[@]}"; do
      for options in "${OPTIONS[@]}"; do
        printf '{"start":{"slew":0,"luff":45,"hoist":1},"end":{"slew":%s,"luff":%s,"hoist":1},"model":"paper-ideal","options":%s}\n' \
          "$slew" "$luff" "$options"
      done
    done
  done
}

count_in() { sqlite3 -batch "$1" 'SELECT count(*) FROM maneuvers' 2>/dev/null || echo 0; }
dump_results() { sqlite3 -batch "$1" 'SELECT key, request, hex(result), solver_version FROM maneuvers ORDER BY key'; }
task_state() { scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }
task_is() { [[ "$(task_state "$1")" == "$2" ]]; }

write_grid
export SWINGFREE_BIN SWINGFREE_SOLVER=simulate
SWINGFREE_BIN=$(cd "$(dirname "$CLI_BIN")" && pwd)

# 1. The reference: one process computes the whole grid.
"$CLI_BIN" precompute --grid "$WORK/grid.json" --db "$WORK/single.db" --jobs 2 --solver simulate \
  2> "$WORK/single.err" || fail "single-process precompute: $(cat "$WORK/single.err")"
[[ "$(count_in "$WORK/single.db")" == "$GRID_SIZE" ]] || fail "single-process precompute: $(count_in "$WORK/single.db") maneuvers"
# Each key's shard by the documented rule (its first 15 hex digits modulo N), computed here
# independently of swingfree.
for ((i = 0; i < SHARDS; ++i)); do : > "$WORK/expected-$i.keys"; done
while read -r key; do
  echo "$key" >> "$WORK/expected-$((16#${key:0:15} % SHARDS)).keys"
done < <(sqlite3 -batch "$WORK/single.db" 'SELECT key FROM maneuvers ORDER BY key')
# The task to cancel: the one with the largest share (at least 10 of 40 keys).
victim=0
for ((i = 1; i < SHARDS; ++i)); do
  (($(wc -l < "$WORK/expected-$i.keys") > $(wc -l < "$WORK/expected-$victim.keys"))) && victim=$i
done
share=$(wc -l < "$WORK/expected-$victim.keys")

# 2. The job array on Slurm.
slurm_start
array=$(sbatch --parsable --array=0-$((SHARDS - 1)) --chdir="$WORK" --output="$WORK/task-%a.log" \
  "$DEPLOY_DIR/slurm/precompute.sbatch" "$WORK/grid.json" "$WORK/out") || fail "sbatch of the array"
victim_db=$WORK/out/shard-$victim-of-$SHARDS.db
victim_has_started() { (($(count_in "$victim_db") >= 2)) && task_is "${array}_$victim" RUNNING; }
wait_until 90 "task $victim running with 2 maneuvers done" victim_has_started
scancel "${array}_$victim"
wait_until 30 "task $victim cancelled" task_is "${array}_$victim" CANCELLED
done_at_cancel=$(count_in "$victim_db")
((done_at_cancel >= 2 && done_at_cancel < share)) ||
  fail "task $victim was not cancelled midway: $done_at_cancel of $share maneuvers done"
scontrol requeue "${array}_$victim" || fail "scontrol requeue ${array}_$victim"
# Slurm (22.05) counts a task ended by scancel as failed for an array-wide afterok:JOBID even
# after its requeue, so the merge depends on each task by its id (docs/deploy.md).
task_ids=$(for ((i = 0; i < SHARDS; ++i)); do printf ':%s_%s' "$array" "$i"; done)
merge_job=$(sbatch --parsable --dependency="afterok$task_ids" --chdir="$WORK" --output="$WORK/merge.log" \
  "$DEPLOY_DIR/slurm/merge.sbatch" "$WORK/out" "$WORK/merged.db") || fail "sbatch of the merge"
wait_until 120 "merge job completed" task_is "$merge_job" COMPLETED
for ((i = 0; i < SHARDS; ++i)); do
  task_is "${array}_$i" COMPLETED || fail "task $i ended $(task_state "${array}_$i")"
done

# The requeued task resumed: its second run found what the first had committed.
starts=$(grep -c '^precompute: .* already in' "$WORK/task-$victim.log" || true)
[[ "$starts" == 2 ]] || fail "task $victim started $starts times, expected 2 (run + requeue)"
grep '^precompute: .* already in' "$WORK/task-$victim.log" | tail -1 |
  grep -q "shard $victim/$SHARDS: $share of them), $done_at_cancel already in" ||
  fail "requeued task $victim did not resume from $done_at_cancel: $(grep 'already in' "$WORK/task-$victim.log" | tail -1)"
grep '^precompute: [0-9]* computed' "$WORK/task-$victim.log" | tail -1 |
  grep -q "^precompute: $((share - done_at_cancel)) computed" ||
  fail "requeued task $victim did not compute exactly the $((share - done_at_cancel)) missing maneuvers"

# Each shard holds exactly its keys; the merge equals the single process, byte for byte.
for ((i = 0; i < SHARDS; ++i)); do
  diff <(sqlite3 -batch "$WORK/out/shard-$i-of-$SHARDS.db" 'SELECT key FROM maneuvers ORDER BY key') \
    "$WORK/expected-$i.keys" > /dev/null || fail "shard $i does not hold exactly the keys of shard $i"
done
[[ "$(sqlite3 -batch "$WORK/merged.db" 'PRAGMA integrity_check')" == ok ]] || fail "merged.db integrity"
cmp <(dump_results "$WORK/merged.db") <(dump_results "$WORK/single.db") ||
  fail "merged shards differ from the single-process precompute"
slurm_stop

# 3. The merged database served: every grid request is answered from the cache.
DB=$WORK/merged.db
start_server --workers 1
served=0
while read -r req; do
  expect_status "$(submit "$req")" 200 "grid request $req"
  [[ "$(field .result.solver.version)" == simulate-bcb-1 ]] || fail "answer without a result: $(body)"
  served=$((served + 1))
done < <(grid_requests)
[[ $served == "$GRID_SIZE" ]] || fail "$served grid requests served"
request GET /metrics > /dev/null
grep -qx "swingfree_cache_hits_total $GRID_SIZE" "$WORK/body" || fail "cache hits: $(grep cache_ "$WORK/body")"
grep -qx 'swingfree_cache_misses_total 0' "$WORK/body" || fail "cache misses: $(grep cache_ "$WORK/body")"
[[ "$(sqlite3 -batch "$DB" 'SELECT count(*) FROM jobs')" == 0 ]] || fail "a grid request started a job"
echo "ok: $GRID_SIZE maneuvers over $SHARDS Slurm tasks (task $victim cancelled at $done_at_cancel/$share, resumed), merged == single-process, all served from the cache"
