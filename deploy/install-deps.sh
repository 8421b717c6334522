#!/usr/bin/env bash
# Installs the Debian packages swingfree builds and tests with, where they are missing.
# Usage: deploy/install-deps.sh [--bench | --build-only]
#   --bench       adds the load generator wrk
#   --build-only  only what building the two binaries needs (the container image's build stage)
set -euo pipefail

build_packages=(build-essential cmake pkg-config libeigen3-dev libnlopt-cxx-dev libcpp-httplib-dev
                nlohmann-json3-dev libsqlite3-dev)
# Tests: GoogleTest and Benchmark, the tools the shell tests drive the binaries with, a private
# Slurm (slurm-wlm, munge) for the job-array test and a YAML parser for the manifest checks.
# nodejs/npm run the web frontend's browser tests (playwright-core from the committed lockfile),
# which drive Debian's headless chromium. clang and its sanitizer and libFuzzer runtimes
# (libclang-rt-14-dev) build the sanitizer and fuzz stages; python3 runs the load tests.
test_packages=(libgtest-dev libbenchmark-dev sqlite3 curl jq slurm-wlm munge python3-yaml
               nodejs npm chromium clang libclang-rt-14-dev python3)
packages=("${build_packages[@]}")
case "${1:-}" in
  --build-only) ;;
  --bench) packages+=("${test_packages[@]}" wrk) ;;
  "") packages+=("${test_packages[@]}") ;;
  *) echo "usage: deploy/install-deps.sh [--bench | --build-only]" >&2; exit 2 ;;
esac

# A package whose command is already on PATH from elsewhere (e.g. a Node.js build that bundles
# npm, which conflicts with Debian's npm package) counts as present.
provided_by_command() {
  case "$1" in
    nodejs) command -v node >/dev/null ;;
    npm) command -v npm >/dev/null ;;
    *) return 1 ;;
  esac
}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" && continue
  provided_by_command "$p" && continue
  missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "installing missing packages: ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "error: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
