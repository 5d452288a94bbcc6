#!/usr/bin/env bash
# Runs the server end-to-end tests (CTest calls this): installs the pinned npm packages when missing, then
# node's test runner on every *.test.mjs, one file at a time (each starts its own servers).
set -euo pipefail
cd "$(dirname "$0")"
if [[ ! -d node_modules ]]; then npm ci --no-audit --no-fund --loglevel=error; fi
exec node --test --test-concurrency=1 "$@" ./*.test.mjs
