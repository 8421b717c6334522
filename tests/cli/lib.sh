# Helpers shared by the CLI end-to-end scripts (sourced; they expect $swingfree to be set and run
# inside a scratch directory).

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_error "message part" args...: exit code 2, the message on stderr, nothing on stdout.
expect_error() {
  local part=$1; shift
  local rc=0
  "$swingfree" "$@" >stdout.txt 2>stderr.txt || rc=$?
  [[ $rc -eq 2 ]] || fail "exit code $rc (want 2) for: $* ; stderr: $(cat stderr.txt)"
  grep -qF -- "$part" stderr.txt || fail "stderr lacks '$part' for: $* ; got: $(cat stderr.txt)"
  [[ ! -s stdout.txt ]] || fail "stdout not empty on error"
  echo "ok: $(cat stderr.txt)"
}

# near A B TOL: |A - B| <= TOL.
near() {
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'
}

# enter_scratch_dir: cd into a fresh temporary directory ($work), removed when the script exits.
enter_scratch_dir() {
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cd "$work"
}
