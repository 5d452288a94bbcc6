#!/usr/bin/env bash
# Makes the viewer's browser libraries (three.js, uPlot, lil-gui; exact versions in package-lock.json) available
# to the server: `npm ci` when node_modules is missing or older than the lock file, then vendor.mjs copies the
# files the page imports to vendor/. Nothing is fetched at run time. deploy/build.sh and the web tests run it.
set -euo pipefail
cd "$(dirname "$0")"
if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
exec node vendor.mjs
