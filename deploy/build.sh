#!/usr/bin/env bash
# Configures and builds stereomocap. Usage: deploy/build.sh [BUILD_DIR] [extra cmake -D flags...]
# Installs missing Debian packages first (deploy/install-deps.sh), so it works on a fresh Debian 12 machine, and
# the web page's npm packages (web/install.sh).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$repo/build"}
shift || true

"$repo/deploy/install-deps.sh"
# The live page's browser libraries (pinned in web/package-lock.json), copied to web/vendor/ for the server.
"$repo/web/install.sh"
cmake -S "$repo" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" -DSMC_WERROR=ON "$@" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
