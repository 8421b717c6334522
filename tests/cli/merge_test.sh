#!/usr/bin/env bash
# End-to-end tests of `swingfree precompute --shard` and `swingfree merge`, one scenario per
# CTest entry (the simulation stand-in solver, so a grid of 24 takes well under a second):
#   merge_test.sh SCENARIO PATH/TO/swingfree
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

scenario=$1
swingfree=$2
enter_scratch_dir

# 4 x 3 ends x 2 option sets = 24 maneuvers.
cat > grid.json <<'JSON'
{"start": {"slew": 0, "luff": 45, "hoist": 1},
 "end": {"slew": {"from": 10, "to": 40, "step": 10}, "luff": [30, 40, 50], "hoist": 1},
 "model": "paper-ideal",
 "options": [{"simulated_duration": 20}, {"max_duration": 4, "simulated_duration": 20}]}
JSON
GRID_SIZE=24

precompute() { "$swingfree" precompute --grid grid.json --solver simulate --jobs 2 "$@" 2>>precompute.err; }
count() { sqlite3 -batch "$1" 'SELECT count(*) FROM maneuvers'; }
keys() { sqlite3 -batch "$1" 'SELECT key FROM maneuvers ORDER BY key'; }
dump() { sqlite3 -batch "$1" 'SELECT key, request, hex(result), solver_version FROM maneuvers ORDER BY key'; }

# shards N: shard-I-of-N.db for every I.
shards() {
  local n=$1 i
  for ((i = 0; i < n; ++i)); do precompute --db "shard-$i-of-$n.db" --shard "$i/$n"; done
}

case $scenario in
  shards_partition)
    # Every key in exactly one shard, the one its first 15 hex digits modulo N name; the
    # union is the whole grid; a shard run twice computes nothing new.
    precompute --db single.db
    [[ $(count single.db) == "$GRID_SIZE" ]] || fail "single: $(count single.db)"
    shards 3
    total=0
    for i in 0 1 2; do
      while read -r key; do
        (( 16#${key:0:15} % 3 == i )) || fail "key $key in shard $i"
      done < <(keys "shard-$i-of-3.db")
      total=$((total + $(count "shard-$i-of-3.db")))
    done
    [[ $total == "$GRID_SIZE" ]] || fail "shards hold $total maneuvers, expected $GRID_SIZE"
    diff <(cat <(keys shard-0-of-3.db) <(keys shard-1-of-3.db) <(keys shard-2-of-3.db) | sort) \
      <(keys single.db) || fail "the shards' union is not the grid"
    : > precompute.err
    precompute --db shard-1-of-3.db --shard 1/3
    grep -q ", 0 to compute" precompute.err || fail "second run of a shard: $(cat precompute.err)"
    echo "ok: 3 shards partition the $GRID_SIZE keys"
    ;;
  merge_equals_single)
    # Merged shards hold what one process computes, byte for byte; merging again is a no-op.
    precompute --db single.db
    shards 4
    "$swingfree" merge --into merged.db shard-*-of-4.db 2> merge.err || fail "merge: $(cat merge.err)"
    grep -q "merged.db holds $GRID_SIZE maneuvers ($GRID_SIZE added, 0 already present)" merge.err ||
      fail "merge summary: $(tail -1 merge.err)"
    grep -q "shard-0-of-4.db (1/4): " merge.err || fail "no progress per input: $(cat merge.err)"
    cmp <(dump merged.db) <(dump single.db) || fail "merged differs from single-process"
    [[ ! -e merged.db-wal || ! -s merged.db-wal ]] || fail "merged.db left a write-ahead log"
    "$swingfree" merge --into merged.db shard-*-of-4.db 2> merge2.err || fail "re-merge: $(cat merge2.err)"
    grep -q "holds $GRID_SIZE maneuvers (0 added, $GRID_SIZE already present)" merge2.err ||
      fail "re-merge changed something: $(tail -1 merge2.err)"
    cmp <(dump merged.db) <(dump single.db) || fail "re-merge changed the bytes"
    echo "ok: merged == single-process; merge is idempotent"
    ;;
  merge_equals_single_default_solver)
    # The same with the default solver (the optimizer): 4 maneuvers, single vs 2 shards merged.
    cat > opt_grid.json <<'JSON'
{"start": {"slew": 0, "luff": 60, "hoist": 1.0},
 "end": {"slew": [20, 40], "luff": [40, 50], "hoist": 1.0},
 "model": "paper-servo", "objective": "residual",
 "options": [{"saturation": "allowed", "max_duration": 6.0}]}
JSON
    "$swingfree" precompute --grid opt_grid.json --db single.db --jobs 2 2>>precompute.err
    for i in 0 1; do
      "$swingfree" precompute --grid opt_grid.json --db "opt-$i.db" --shard "$i/2" --jobs 1 2>>precompute.err
    done
    [[ $(count single.db) == 4 ]] || fail "single: $(count single.db) maneuvers; $(cat precompute.err)"
    "$swingfree" merge --into merged.db opt-0.db opt-1.db 2> merge.err || fail "merge: $(cat merge.err)"
    cmp <(dump merged.db) <(dump single.db) || fail "merged differs from single-process (default solver)"
    echo "ok: default solver: merged == single-process"
    ;;
  merge_conflict)
    # One key with other result bytes in a second file: reported with both files, nothing written.
    shards 2
    cp shard-0-of-2.db other.db
    key=$(keys other.db | head -1)
    sqlite3 -batch other.db "UPDATE maneuvers SET result = replace(result, '\"evaluations\":1', '\"evaluations\":2') WHERE key = '$key'"
    expect_error "nothing written" merge --into merged.db shard-0-of-2.db shard-1-of-2.db other.db
    grep -qF "conflict: key $key: different bytes in other.db and shard-0-of-2.db" stderr.txt ||
      fail "conflict not reported with both files: $(cat stderr.txt)"
    [[ ! -e merged.db ]] || fail "a conflicting merge left merged.db"
    "$swingfree" merge --into target.db shard-0-of-2.db 2>/dev/null
    before=$(dump target.db)
    expect_error "nothing written" merge --into target.db shard-1-of-2.db other.db
    [[ "$(dump target.db)" == "$before" ]] || fail "a conflicting merge changed the existing target"
    ;;
  merge_bad_input)
    # Exit 2 naming the file, target untouched: missing file, not a database, another schema
    # version, a damaged file, the target itself, no inputs.
    shards 2
    "$swingfree" merge --into target.db shard-0-of-2.db 2>/dev/null
    before=$(dump target.db)
    expect_error "missing.db: no such database file" merge --into target.db shard-1-of-2.db missing.db
    echo "not a database" > text.db
    expect_error "text.db: not a usable maneuver database" merge --into target.db shard-1-of-2.db text.db
    cp shard-1-of-2.db future.db
    sqlite3 -batch future.db 'PRAGMA user_version = 99'
    expect_error "future.db: not a usable maneuver database" merge --into target.db future.db
    grep -q "schema version 99" stderr.txt || fail "schema version not named: $(cat stderr.txt)"
    # Damage: overwrite the file's second page (a table's b-tree) with garbage.
    cp shard-1-of-2.db damaged.db
    sqlite3 -batch damaged.db 'PRAGMA journal_mode=DELETE' >/dev/null
    page=$(sqlite3 -batch damaged.db 'PRAGMA page_size')
    dd if=/dev/urandom of=damaged.db bs="$page" seek=1 count=1 conv=notrunc status=none
    expect_error "damaged.db: " merge --into target.db damaged.db
    expect_error "is the --into database itself" merge --into target.db target.db
    expect_error "no SHARD.db to merge" merge --into target.db
    expect_error "--into: required option is missing" merge shard-1-of-2.db
    [[ "$(dump target.db)" == "$before" ]] || fail "a refused merge changed the target"
    ;;
  shard_bad_option)
    for bad in 3/3 1 a/2 1/0 -1/2 1/100001 1/2x; do
      expect_error "--shard" precompute --grid grid.json --db x.db --solver simulate --shard "$bad"
    done
    [[ ! -e x.db ]] || fail "a refused precompute created its database"
    ;;
  *) fail "unknown scenario $scenario" ;;
esac
