#!/usr/bin/env bash
# Builds swingfree and starts the maneuver server on 127.0.0.1 with its database under ./data/.
# Options after the script name go to swingfree-server (see `swingfree-server --help`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target swingfree-server swingfree web_frontend
mkdir -p data
exec build/server/swingfree-server --host "${SWINGFREE_HOST:-127.0.0.1}" \
  --db "${SWINGFREE_DB:-data/maneuvers.db}" "$@"
