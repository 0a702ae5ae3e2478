#!/usr/bin/env bash
# Start-up of a container or machine: wait for the database, migrate it, then run
# `mlsweep serve` or `mlsweep worker` with the given arguments.
#   deploy/start.sh serve --host 0.0.0.0 --port 8000
#   deploy/start.sh worker
# Settings come from the environment (MLSWEEP_DB, RAY_ADDRESS, MLSWEEP_API_TOKEN, ...).
set -euo pipefail
MLSWEEP=${MLSWEEP:-mlsweep}
"$MLSWEEP" migrate --wait "${MLSWEEP_DB_WAIT:-60}"
exec "$MLSWEEP" "$@"
