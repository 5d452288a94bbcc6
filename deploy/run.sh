#!/usr/bin/env bash
# Quick start, first command: builds stereomocap and serves the bundled recording (played in a loop at its
# own frame rate); prints the URL to open. Usage: deploy/run.sh [extra arguments for `stereomocap serve`]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
"$repo/deploy/build.sh" "$repo/build"
exec "$repo/build/server/stereomocap" serve "$@"
