#!/usr/bin/env bash
# Runs the browser tests (CTest calls this): makes sure the page's libraries are vendored (web/install.sh),
# installs the pinned playwright-core when missing or outdated, then node's test runner on every *.test.mjs,
# one file at a time (each starts its own servers and browser).
set -euo pipefail
cd "$(dirname "$0")"
../../web/install.sh >/dev/null
if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
exec node --test --test-concurrency=1 "$@" ./*.test.mjs
