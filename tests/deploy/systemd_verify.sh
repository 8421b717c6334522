#!/usr/bin/env bash
# deploy/systemd/swingfree.service passes `systemd-analyze verify` without a single warning.
# The unit's binary is not installed here, so a copy whose ExecStart names the built binary is
# verified (the only change); its flags are checked against --help by manifests_test.py.
#   systemd_verify.sh UNIT SERVER_BIN
set -euo pipefail
unit=$1
server_bin=$2
if ! command -v systemd-analyze >/dev/null; then
  echo "SKIP: systemd-analyze is not installed"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -q '^ExecStart=/usr/local/bin/swingfree-server ' "$unit" || { echo "FAIL: unexpected ExecStart in $unit" >&2; exit 1; }
sed "s|^ExecStart=/usr/local/bin/swingfree-server |ExecStart=$server_bin |" "$unit" > "$work/swingfree.service"
rc=0
systemd-analyze verify "$work/swingfree.service" > "$work/out" 2>&1 || rc=$?
if [[ $rc -ne 0 || -s "$work/out" ]]; then
  echo "FAIL: systemd-analyze verify (exit $rc):" >&2
  cat "$work/out" >&2
  exit 1
fi
echo "ok: $unit verified clean"
