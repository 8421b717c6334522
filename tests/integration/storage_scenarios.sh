#!/usr/bin/env bash
# Storage faults against the real swingfree-server: the database filling up (--db-max-bytes
# lowers SQLite's max_page_count) and files that are no swingfree database at start.
# usage: storage_scenarios.sh SCENARIO SERVER_BIN
# Each scenario is its own CTest entry (tests/integration/CMakeLists.txt).
SCENARIO=$1
SERVER_BIN=$2
source "$(dirname "$0")/lib.sh"

# The database's own verdict on the file, and that every done job has its maneuver.
expect_intact() {
  [[ "$(sql 'PRAGMA integrity_check')" == ok ]] || fail "integrity_check: $(sql 'PRAGMA integrity_check')"
  [[ "$(sql "SELECT count(*) FROM jobs WHERE state = 'done' AND key NOT IN (SELECT key FROM maneuvers)")" == 0 ]] \
    || fail "a done job without its maneuver: $(sql "SELECT id, state, key, error FROM jobs"; sql "SELECT key FROM maneuvers")"
}

scenario_disk_full() {
  # Room for the schema and a few maneuvers (each result is ~40 kB of JSON).
  start_server --workers 1 --db-max-bytes 200000
  local slew status failed_slew="" stored=0
  for slew in $(seq 10 2 60); do
    status=$(submit "$(slow_request 20 "$slew")" '?wait=20')
    if [[ "$status" == 200 ]]; then
      stored=$((stored + 1))
      continue
    fi
    failed_slew=$slew
    break
  done
  [[ -n "$failed_slew" ]] || fail "the database never filled up ($stored maneuvers stored)"
  (( stored >= 1 )) || fail "not even one maneuver fitted"
  # The job that did not fit failed with the reason, or the submission itself was refused.
  if [[ "$status" == 202 ]]; then
    local id
    id=$(field .id)
    wait_job_state "$id" failed
    [[ "$(field .error)" == *"storage failed"*"full"* ]] || fail "job error: $(body)"
  else
    expect_status "$status" 507 "submission to a full database"
    [[ "$(field .error.code)" == storage_full ]] || fail "507 body: $(body)"
  fi
  # Still up, every stored maneuver served, the file intact.
  expect_status "$(request GET /healthz)" 200 "healthz with a full database"
  expect_status "$(submit "$(slow_request 20 10)")" 200 "a stored maneuver with a full database"
  expect_intact

  # Room returns (two maneuvers deleted by an operator; their pages are reused): the request
  # that did not fit now completes.
  sql "DELETE FROM maneuvers WHERE rowid IN (SELECT rowid FROM maneuvers ORDER BY rowid LIMIT 2)"
  expect_status "$(submit "$(slow_request 20 "$failed_slew")" '?wait=20')" 200 "the request that did not fit, once there is room"
  [[ "$(sql 'PRAGMA integrity_check')" == ok ]] || fail "integrity_check after recovery"
  stop_server
}

# start_refused FILE MESSAGE: the server refuses FILE as its --db with exit 2 and MESSAGE.
start_refused() {
  local out rc
  set +e
  out=$("$SERVER_BIN" --port 0 --db "$1" --solver simulate 2>&1); rc=$?
  set -e
  [[ $rc == 2 && "$out" == *"$2"* ]] || fail "--db $1: rc $rc, '$out'"
}

scenario_bad_database_files() {
  # Not SQLite at all.
  printf 'just some text, not a database\n%.0s' $(seq 200) > "$WORK/text.db"
  cp "$WORK/text.db" "$WORK/text.before"
  start_refused "$WORK/text.db" "cannot be opened as a swingfree database"
  cmp -s "$WORK/text.db" "$WORK/text.before" || fail "the refused text file was changed"
  # Another program's SQLite database.
  sqlite3 "$WORK/other.db" "CREATE TABLE invoices (id INTEGER PRIMARY KEY, total REAL); INSERT INTO invoices VALUES (1, 9.5);"
  start_refused "$WORK/other.db" "is not a swingfree database: it has tables (invoices)"
  [[ "$(sqlite3 "$WORK/other.db" "SELECT count(*) FROM sqlite_master WHERE name = 'jobs'")" == 0 ]] \
    || fail "swingfree tables were added to another program's database"
  # A swingfree database whose pages were overwritten.
  start_server
  expect_status "$(submit "$(slow_request 20)" '?wait=20')" 200 "a maneuver to corrupt"
  stop_server
  sqlite3 "$DB" "PRAGMA wal_checkpoint(TRUNCATE);" > /dev/null
  local size
  size=$(stat -c %s "$DB")
  dd if=/dev/urandom of="$DB" bs=4096 seek=1 count=$((size / 4096 - 1)) conv=notrunc status=none
  start_refused "$DB" "swingfree.db"
  local out
  set +e
  out=$("$SERVER_BIN" --port 0 --db "$DB" 2>&1)
  set -e
  [[ "$out" == *"corrupt"* || "$out" == *"malformed"* || "$out" == *"not a database"* ]] \
    || fail "corrupt database message: '$out'"
}

"scenario_$SCENARIO"
echo "PASS: $SCENARIO"
