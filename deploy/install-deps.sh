#!/usr/bin/env bash
# Installs the Debian packages swingfree builds and tests with, where they are missing.
# Usage: deploy/install-deps.sh [--bench]   (--bench adds the load generator wrk)
set -euo pipefail

packages=(build-essential cmake pkg-config libeigen3-dev libnlopt-cxx-dev libcpp-httplib-dev
          nlohmann-json3-dev libsqlite3-dev sqlite3 libgtest-dev libbenchmark-dev curl jq
          nodejs npm chromium)
# nodejs/npm run the web frontend's browser tests (playwright-core from the committed lockfile),
# which drive Debian's headless chromium.
if [[ "${1:-}" == "--bench" ]]; then packages+=(wrk); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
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
