# Sourced by the benchmark scripts: starts swingfree-server on a free loopback port with a database
# in $WORK and waits until it prints its port (at most 10 s).
# start_bench_server SERVER [options...]: sets PID and PORT.
start_bench_server() {
  local server=$1
  shift
  "$server" --host 127.0.0.1 --port 0 --db "$WORK/bench.db" "$@" > "$WORK/out" 2>&1 &
  PID=$!
  PORT=""
  for _ in $(seq 100); do
    PORT=$(sed -n 's/^listening on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$WORK/out")
    [[ -n "$PORT" ]] && return 0
    sleep 0.1
  done
  echo "server did not start: $(cat "$WORK/out")" >&2
  exit 1
}
