#!/usr/bin/env bash
# swingfree-server --seed-db: two servers (replicas) each with its own writable cache and one
# shared read-only seed database, a merged precompute. Usage:
#   seed_test.sh SCENARIO SERVER_BIN SWINGFREE_BIN
set -euo pipefail
scenario=$1
SERVER_BIN=$2
CLI_BIN=$3
source "$(dirname "$0")/lib.sh"
REPLICA_PIDS=()
trap 'for p in "${REPLICA_PIDS[@]}"; do kill -9 "$p" 2>/dev/null || true; done; cleanup' EXIT

SEED=$WORK/seed.db
ENDS=(10 20 30 40 50 60)
req() { printf '{"start":{"slew":0,"luff":45,"hoist":1},"end":{"slew":%s,"luff":40,"hoist":1},"model":"paper-ideal","options":{"simulated_duration":20}}' "$1"; }

# The seed: the grid precomputed in two shards and merged, then made read-only.
make_seed() {
  printf '{"start":{"slew":0,"luff":45,"hoist":1},"end":{"slew":[%s],"luff":40,"hoist":1},"model":"paper-ideal","options":{"simulated_duration":20}}' \
    "$(IFS=,; echo "${ENDS[*]}")" > "$WORK/grid.json"
  for i in 0 1; do
    "$CLI_BIN" precompute --grid "$WORK/grid.json" --db "$WORK/shard-$i.db" --shard "$i/2" \
      --solver simulate 2>> "$WORK/seed.err" || fail "precompute: $(cat "$WORK/seed.err")"
  done
  "$CLI_BIN" merge --into "$SEED" "$WORK"/shard-?.db 2>> "$WORK/seed.err" || fail "merge: $(cat "$WORK/seed.err")"
  chmod 0444 "$SEED"
}

metric() { request GET /metrics > /dev/null; sed -n "s/^$1 //p" "$WORK/body"; }

scenario_two_replicas() {
  make_seed
  local seed_sum
  seed_sum=$(sha256sum < "$SEED")
  local bases=() dbs=()
  for name in a b; do
    DB=$WORK/$name.db
    start_server --workers 1 --seed-db "$SEED"
    REPLICA_PIDS+=("$SERVER_PID")
    bases+=("$BASE")
    dbs+=("$DB")
  done
  SERVER_PID=""
  local i slew
  for i in 0 1; do
    BASE=${bases[i]}
    for slew in "${ENDS[@]}"; do
      expect_status "$(submit "$(req "$slew")")" 200 "replica $i, seeded end slew $slew"
      local key
      key=$(field .key)
      expect_status "$(request GET "/v1/maneuvers/$key")" 200 "replica $i, GET of seeded $key"
    done
    [[ "$(metric swingfree_seed_hits_total)" == "$((2 * ${#ENDS[@]}))" ]] || fail "replica $i: seed hits $(metric swingfree_seed_hits_total)"
    [[ "$(metric swingfree_cache_hits_total)" == "${#ENDS[@]}" ]] || fail "replica $i: cache hits"
    [[ "$(metric swingfree_cache_misses_total)" == 0 ]] || fail "replica $i: cache misses"
    [[ "$(sqlite3 -batch "${dbs[i]}" 'SELECT count(*) FROM maneuvers') $(sqlite3 -batch "${dbs[i]}" 'SELECT count(*) FROM jobs')" == "0 0" ]] ||
      fail "replica $i copied seed maneuvers or started jobs"
  done
  # A miss is computed by the replica that got it, into its own cache; the seed is untouched.
  BASE=${bases[0]}
  expect_status "$(submit "$(req 75)" '?wait=30')" 200 "replica 0, a request not in the seed"
  [[ "$(sqlite3 -batch "${dbs[0]}" 'SELECT count(*) FROM maneuvers')" == 1 ]] || fail "miss not cached on replica 0"
  BASE=${bases[1]}
  expect_status "$(submit "$(req 75)")" 202 "replica 1, the same request (not in its cache or the seed)"
  [[ "$(sha256sum < "$SEED")" == "$seed_sum" ]] || fail "the seed database changed"
  ls "$SEED"-* >/dev/null 2>&1 && fail "the seed database got side files: $(ls "$SEED"-*)"
  echo "ok: two replicas served ${#ENDS[@]} seeded maneuvers each from one read-only seed"
}

scenario_bad_seed() {
  local rc=0
  "$SERVER_BIN" --port 0 --db "$DB" --seed-db "$WORK/missing.db" > /dev/null 2> "$WORK/err" || rc=$?
  [[ $rc == 2 ]] && grep -q -- "--seed-db: .*missing.db" "$WORK/err" || fail "missing seed: exit $rc, $(cat "$WORK/err")"
  make_seed
  chmod 0644 "$SEED"
  sqlite3 -batch "$SEED" 'PRAGMA user_version = 99'
  rc=0
  "$SERVER_BIN" --port 0 --db "$DB" --seed-db "$SEED" > /dev/null 2> "$WORK/err" || rc=$?
  [[ $rc == 2 ]] && grep -q -- "--seed-db: .*seed.db: database schema version 99" "$WORK/err" ||
    fail "seed of another schema version: exit $rc, $(cat "$WORK/err")"
  echo "ok: bad seeds refused with exit 2"
}

"scenario_$scenario"
