#!/usr/bin/env bash
# Runs the browser tests: installs playwright-core from the committed lockfile (npm ci) into the
# build folder, starts swingfree-server on a free loopback port with the built web root and a
# temporary database, and drives Debian's headless chromium through the page.
# usage: run.sh SERVER_BIN WEB_ROOT BUILD_WEB_DIR
set -euo pipefail
SERVER_BIN=$1
WEB_ROOT=$2
OUT=$3
HERE=$(cd "$(dirname "$0")/.." && pwd)
for tool in node npm chromium; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool not found (deploy/install-deps.sh installs it)" >&2; exit 1; }
done

# playwright-core exactly as locked, installed once per lockfile.
NODE_DIR="$OUT/node"
mkdir -p "$NODE_DIR"
if ! cmp -s "$HERE/package-lock.json" "$NODE_DIR/package-lock.json" || [[ ! -d "$NODE_DIR/node_modules" ]]; then
  cp "$HERE/package.json" "$HERE/package-lock.json" "$NODE_DIR/"
  (cd "$NODE_DIR" && npm ci --no-audit --no-fund --loglevel=error)
fi
cp "$HERE/tests/browser_test.mjs" "$NODE_DIR/"

WORK=$(mktemp -d "${TMPDIR:-/tmp}/swingfree-web.XXXXXX")
PID=""
trap '[[ -n "$PID" ]] && kill "$PID" 2>/dev/null; wait 2>/dev/null; rm -rf "$WORK"' EXIT
"$SERVER_BIN" --host 127.0.0.1 --port 0 --db "$WORK/web.db" --workers 2 --web-root "$WEB_ROOT" \
  > "$WORK/out" 2> "$WORK/err" &
PID=$!
PORT=""
for _ in $(seq 100); do
  PORT=$(sed -n 's/^listening on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$WORK/out")
  [[ -n "$PORT" ]] && break
  sleep 0.1
done
[[ -n "$PORT" ]] || { echo "FAIL: server did not start: $(cat "$WORK/err")" >&2; exit 1; }

timeout 150 node "$NODE_DIR/browser_test.mjs" "http://127.0.0.1:$PORT" "$OUT/screenshots"
echo "screenshots in $OUT/screenshots"
