#!/usr/bin/env bash
# Measures what a maneuver grid costs: runs `swingfree precompute` on one thread over a grid
# (default examples/grid.json) into a fresh database and prints maneuvers per core-hour, the
# core-hours of a 10^5-maneuver grid at that rate, and the peak memory of the process. These are
# the sizing figures of docs/deploy.md (Slurm --cpus-per-task and Kubernetes resource requests).
#
#   scripts/measure_throughput.sh [GRID] [SOLVER]
#
# Environment: SWINGFREE (default build/clients/cli/swingfree).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
grid="${1:-$root/examples/grid.json}"
solver=()
[[ -n "${2:-}" ]] && solver=(--solver "$2")
swingfree="${SWINGFREE:-$root/build/clients/cli/swingfree}"
[[ -x "$swingfree" ]] || { echo "error: no $swingfree (build first, or set SWINGFREE)" >&2; exit 2; }
[[ -f "$grid" ]] || { echo "error: GRID: no such file: $grid" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# %U/%S: CPU seconds in user and kernel mode; %e wall seconds; %M peak resident set, KiB.
/usr/bin/time -f '%U %S %e %M' -o "$work/time" \
  "$swingfree" precompute --grid "$grid" --db "$work/m.db" --jobs 1 "${solver[@]}" 2> "$work/err" ||
  { cat "$work/err" >&2; exit 1; }
read -r user_s sys_s wall_s rss_kib < "$work/time"
count=$(sqlite3 -batch "$work/m.db" 'SELECT count(*) FROM maneuvers')
awk -v n="$count" -v u="$user_s" -v s="$sys_s" -v w="$wall_s" -v m="$rss_kib" -v g="$grid" 'BEGIN {
  cpu = u + s; per = cpu / n; rate = 3600 / per
  printf "grid %s: %d maneuvers, %.1f s CPU (%.1f s wall) on one thread\n", g, n, cpu, w
  printf "CPU per maneuver: %.3f s\n", per
  printf "maneuvers per core-hour: %.0f\n", rate
  printf "10^5-maneuver grid: %.1f core-hours\n", 1e5 / rate
  printf "peak memory: %.0f MiB\n", m / 1024
}'
