#!/usr/bin/env bash
# Quick start, first command: builds stereomocap and runs it on the bundled recording.
# Usage: deploy/run.sh [extra arguments for `stereomocap process`]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
"$repo/deploy/build.sh" "$repo/build"
exec "$repo/build/server/stereomocap" process "$repo/recordings/sample" --csv "$repo/build/sample.csv" "$@"
