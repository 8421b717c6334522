#!/usr/bin/env bash
# Access control against the real swingfree-server: bearer tokens, CORS, request ids and the
# access log, and the connection front's answers to requests over its limits.
# usage: access_scenarios.sh SCENARIO SERVER_BIN
# Each scenario is its own CTest entry (tests/integration/CMakeLists.txt).
SCENARIO=$1
SERVER_BIN=$2
source "$(dirname "$0")/lib.sh"

expect_error_code() {
  [[ "$(field .error.code)" == "$1" ]] || fail "$2: error code '$(field .error.code)', expected $1; body $(body)"
}

# header NAME: the value of a response header in $WORK/headers (last one, CR stripped).
header() {
  grep -i "^$1:" "$WORK/headers" | tail -1 | cut -d: -f2- | sed 's/^ //' | tr -d '\r'
}

scenario_tokens() {
  printf 'first-token\n\n  second-token  \n' > "$WORK/tokens"
  start_server --token-file "$WORK/tokens" --workers 1
  local req
  req=$(slow_request 20)
  expect_status "$(request POST /v1/maneuvers -D "$WORK/headers" --data-binary "$req")" 401 "POST without a token"
  expect_error_code unauthorized "POST without a token"
  [[ "$(field .error.path)" == Authorization ]] || fail "401 path: $(body)"
  [[ "$(header WWW-Authenticate)" == Bearer ]] || fail "WWW-Authenticate: $(cat "$WORK/headers")"
  expect_status "$(request POST /v1/maneuvers -H 'Authorization: Bearer first-tokeN' --data-binary "$req")" 401 "wrong token"
  expect_status "$(request POST /v1/maneuvers -H 'Authorization: Bearer first-token-and-more' --data-binary "$req")" 401 "longer token"
  expect_status "$(request POST /v1/maneuvers -H 'Authorization: first-token' --data-binary "$req")" 401 "no Bearer scheme"
  [[ "$(sql 'SELECT count(*) FROM jobs')" == 0 ]] || fail "a refused POST created a job"
  # Blanks around a token in the file do not count; the second token works as well as the first.
  expect_status "$(request POST '/v1/maneuvers?wait=20' -H 'Authorization: Bearer second-token' --data-binary "$req")" 200 "second token"
  expect_status "$(request POST /v1/maneuvers -H 'Authorization: Bearer first-token' --data-binary "$(slow_request 40000 31)")" 202 "first token"
  local id
  id=$(field .id)
  expect_status "$(request DELETE "/v1/jobs/$id")" 401 "DELETE without a token"
  expect_status "$(request DELETE "/v1/jobs/$id" -H 'Authorization: Bearer first-token')" 200 "DELETE with a token"
  # Reads stay open.
  expect_status "$(request GET "/v1/jobs/$id")" 200 "GET without a token"
  expect_status "$(request GET /v1/models)" 200 "GET models without a token"
  stop_server

  start_server --token-file "$WORK/tokens" --protect-reads
  expect_status "$(request GET /v1/models)" 401 "protected read without a token"
  expect_error_code unauthorized "protected read"
  expect_status "$(request GET /v1/models -H 'Authorization: Bearer second-token')" 200 "protected read with a token"
  expect_status "$(request GET /healthz)" 200 "healthz stays open"
  expect_status "$(request GET /readyz)" 200 "readyz stays open"
  stop_server

  # Start-up refuses what cannot work.
  local out rc
  set +e
  out=$("$SERVER_BIN" --port 0 --db "$DB" --token-file "$WORK/none" 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"--token-file: cannot read '$WORK/none'"* ]] || fail "missing token file: rc $rc, '$out'"
  printf '\n  \n' > "$WORK/empty"
  out=$("$SERVER_BIN" --port 0 --db "$DB" --token-file "$WORK/empty" 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"holds no token"* ]] || fail "empty token file: rc $rc, '$out'"
  out=$("$SERVER_BIN" --port 0 --db "$DB" --protect-reads 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"--protect-reads needs --token-file"* ]] || fail "--protect-reads alone: rc $rc, '$out'"
  set -e
}

scenario_cors() {
  printf 'tok\n' > "$WORK/tokens"
  start_server --token-file "$WORK/tokens" --cors-origin https://a.example \
    --cors-origin http://b.example:8000
  # Preflight of an allowed origin: no token needed, the methods and headers a client sends.
  local status
  status=$(curl -s -o "$WORK/body" -D "$WORK/headers" -w '%{http_code}' -X OPTIONS \
    -H 'Origin: http://b.example:8000' -H 'Access-Control-Request-Method: POST' \
    -H 'Access-Control-Request-Headers: authorization, content-type' "$BASE/v1/maneuvers")
  expect_status "$status" 204 "preflight"
  [[ "$(header Access-Control-Allow-Origin)" == http://b.example:8000 ]] || fail "preflight origin: $(cat "$WORK/headers")"
  [[ "$(header Access-Control-Allow-Methods)" == *POST* && "$(header Access-Control-Allow-Methods)" == *DELETE* ]] \
    || fail "preflight methods: $(cat "$WORK/headers")"
  [[ "$(header Access-Control-Allow-Headers)" == *Authorization* && "$(header Access-Control-Allow-Headers)" == *Content-Type* ]] \
    || fail "preflight headers: $(cat "$WORK/headers")"
  # Preflight of another origin: refused, and nothing tells the browser it may go on.
  status=$(curl -s -o "$WORK/body" -D "$WORK/headers" -w '%{http_code}' -X OPTIONS \
    -H 'Origin: https://evil.example' -H 'Access-Control-Request-Method: POST' "$BASE/v1/maneuvers")
  expect_status "$status" 403 "preflight of another origin"
  expect_error_code origin_not_allowed "preflight of another origin"
  if grep -qi '^Access-Control-Allow-Origin' "$WORK/headers"; then fail "another origin allowed: $(cat "$WORK/headers")"; fi
  # The requests themselves carry the origin's headers, errors included.
  expect_status "$(request GET /v1/models -D "$WORK/headers" -H 'Origin: https://a.example')" 200 "GET from an allowed origin"
  [[ "$(header Access-Control-Allow-Origin)" == https://a.example ]] || fail "GET origin: $(cat "$WORK/headers")"
  [[ "$(header Access-Control-Expose-Headers)" == *X-Request-Id* && "$(header Access-Control-Expose-Headers)" == *Location* ]] \
    || fail "exposed headers: $(cat "$WORK/headers")"
  [[ "$(header Vary)" == Origin ]] || fail "Vary: $(cat "$WORK/headers")"
  expect_status "$(request POST /v1/maneuvers -D "$WORK/headers" -H 'Origin: https://a.example' --data-binary '{}')" 401 "POST without a token from an allowed origin"
  [[ "$(header Access-Control-Allow-Origin)" == https://a.example ]] || fail "401 lacks the origin: $(cat "$WORK/headers")"
  expect_status "$(request GET /v1/models -D "$WORK/headers" -H 'Origin: https://evil.example')" 200 "GET from another origin"
  if grep -qi '^Access-Control-Allow-Origin' "$WORK/headers"; then fail "another origin allowed on GET"; fi
  stop_server

  local out rc
  set +e
  out=$("$SERVER_BIN" --cors-origin https://a.example/path 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"--cors-origin: 'https://a.example/path' is not an origin"* ]] || fail "bad origin: rc $rc, '$out'"
  set -e
}

scenario_request_id_and_access_log() {
  start_server
  expect_status "$(request GET /v1/models -D "$WORK/headers" -H 'X-Request-Id: trace-42.a:b_c')" 200 "GET with an id"
  [[ "$(header X-Request-Id)" == trace-42.a:b_c ]] || fail "id not echoed: $(cat "$WORK/headers")"
  expect_status "$(request GET /v1/models -D "$WORK/headers")" 200 "GET without an id"
  local generated
  generated=$(header X-Request-Id)
  [[ "$generated" =~ ^[0-9a-f]{16}$ ]] || fail "generated id '$generated'"
  expect_status "$(request GET /v1/models -D "$WORK/headers" -H 'X-Request-Id: has spaces and "quotes"')" 200 "GET with an unfit id"
  [[ "$(header X-Request-Id)" =~ ^[0-9a-f]{16}$ ]] || fail "unfit id echoed: $(cat "$WORK/headers")"
  expect_status "$(request GET /nowhere -D "$WORK/headers" -H 'X-Request-Id: missing-1')" 404 "unknown route"
  [[ "$(header X-Request-Id)" == missing-1 ]] || fail "404 without the id"
  expect_status "$(request POST /v1/maneuvers -D "$WORK/headers" -H 'X-Request-Id: bad-json-1' --data-binary '{"start":')" 400 "bad JSON"
  [[ "$(header X-Request-Id)" == bad-json-1 ]] || fail "400 without the id"
  # The front's own refusals carry an id too.
  head -c 20000 /dev/zero | tr '\0' a > "$WORK/big_header"
  expect_status "$(request GET /healthz -D "$WORK/headers" -H "X-Big: $(cat "$WORK/big_header")")" 431 "oversized headers"
  expect_error_code headers_too_large "oversized headers"
  [[ "$(header X-Request-Id)" =~ ^[0-9a-f]{16}$ ]] || fail "431 without an id: $(cat "$WORK/headers")"

  # One JSON line per answered request, with its id, method, path, status and duration.
  sleep 0.2
  grep '^{' "$WORK/server.err" > "$WORK/access.log" || fail "no access log on stderr"
  jq -e . "$WORK/access.log" > /dev/null || fail "access log lines are not JSON: $(head -3 "$WORK/access.log")"
  [[ "$(jq -c 'select(.request_id == "trace-42.a:b_c") | [.method, .path, .status]' "$WORK/access.log")" == '["GET","/v1/models",200]' ]] \
    || fail "access log line of trace-42: $(grep trace-42 "$WORK/access.log")"
  [[ "$(jq -r "select(.request_id == \"$generated\") | .status" "$WORK/access.log")" == 200 ]] || fail "generated id not logged"
  [[ "$(jq -r 'select(.request_id == "missing-1") | .status' "$WORK/access.log")" == 404 ]] || fail "404 not logged"
  [[ "$(jq -r 'select(.request_id == "bad-json-1") | .status' "$WORK/access.log")" == 400 ]] || fail "400 not logged"
  [[ "$(jq -r 'select(.status == 431) | .status' "$WORK/access.log")" == 431 ]] || fail "431 not logged"
  jq -e -s 'map(select(.request_id == "trace-42.a:b_c")) | length == 1 and (.[0] | (.duration_ms | type) == "number" and (.time | test("Z$")) and .remote == "127.0.0.1" and .bytes > 0)' \
    "$WORK/access.log" > /dev/null || fail "access log fields: $(grep trace-42 "$WORK/access.log")"
  local requests
  # 6 requests above, plus the /readyz polls of start_server (each logged).
  requests=$(jq -r 'select(.path != "/readyz") | .status' "$WORK/access.log" | wc -l)
  [[ "$requests" == 6 ]] || fail "$requests access log lines besides /readyz, expected 6: $(cat "$WORK/access.log")"
  stop_server

  : > "$WORK/server.err"
  start_server --access-log off
  expect_status "$(request GET /v1/models)" 200 "GET with the log off"
  if grep -q '^{' "$WORK/server.err"; then fail "--access-log off still logs: $(head -2 "$WORK/server.err")"; fi
}

scenario_limits() {
  start_server --max-url-bytes 1024 --max-header-bytes 4096 --max-body-bytes 65536 --max-buffered-bytes 131072
  local long
  long=$(head -c 2000 /dev/zero | tr '\0' a)
  expect_status "$(request GET "/v1/maneuvers/$long")" 414 "long URL"
  expect_error_code uri_too_long "long URL"
  expect_status "$(request GET /healthz -H "X-Big: $(head -c 5000 /dev/zero | tr '\0' a)")" 431 "big headers"
  expect_error_code headers_too_large "big headers"
  head -c 70000 /dev/zero | tr '\0' ' ' > "$WORK/big.json"
  expect_status "$(request POST /v1/simulate --data-binary "@$WORK/big.json")" 413 "big body"
  expect_error_code payload_too_large "big body"
  [[ "$(field .error.message)" == "request body exceeds 65536 bytes" ]] || fail "413 message: $(body)"
  expect_status "$(request POST /v1/simulate -H 'Transfer-Encoding: chunked' --data-binary '{}')" 411 "chunked body"
  expect_error_code length_required "chunked body"
  # A body just under the limit, sent after "Expect: 100-continue", is read and parsed.
  { printf '{"model":"paper-ideal","start":{"slew":10,"luff":45,"hoist":1},"bcb":{"slew":{"tp1":1,"tp2":1,"tf":4,"dist":20}},"duration":6'
    head -c 60000 /dev/zero | tr '\0' ' '; printf '}'; } > "$WORK/padded.json"
  expect_status "$(request POST /v1/simulate -H 'Expect: 100-continue' --data-binary "@$WORK/padded.json")" 200 "body after 100-continue"
  [[ "$(field .samples)" == 601 ]] || fail "simulate after 100-continue: $(field .samples)"
  # Several requests on one kept-alive connection.
  local statuses
  statuses=$(curl -s -w '%{http_code} %{num_connects}\n' -o /dev/null "$BASE/healthz" \
    -o /dev/null "$BASE/v1/models" -o /dev/null "$BASE/healthz")
  [[ "$(echo "$statuses" | awk '{print $1}' | sort -u)" == 200 ]] || fail "keep-alive statuses: $statuses"
  [[ "$(echo "$statuses" | awk '{s += $2} END {print s}')" == 1 ]] || fail "keep-alive used more than one connection: $statuses"
  expect_status "$(request GET /healthz)" 200 "healthz after the refusals"

  local out rc
  set +e
  out=$("$SERVER_BIN" --max-body-bytes 2000000 --max-buffered-bytes 1000000 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"--max-body-bytes 2000000 exceeds --max-buffered-bytes 1000000"* ]] || fail "nested limits: rc $rc, '$out'"
  out=$("$SERVER_BIN" --max-url-bytes 9000 2>&1); rc=$?
  [[ $rc == 2 && "$out" == *"--max-url-bytes: '9000' is not an integer in [256, 8192]"* ]] || fail "URL limit: rc $rc, '$out'"
  set -e
}

"scenario_$SCENARIO"
echo "PASS: $SCENARIO"
