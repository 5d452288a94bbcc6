#!/usr/bin/env bash
# Quick start, second command: builds stereomocap and runs every test with CTest (unit, end-to-end,
# accuracy). Usage: deploy/test.sh [--sanitize] [extra ctest arguments]
#   --sanitize  builds in build-asan with AddressSanitizer and UndefinedBehaviorSanitizer (the CI build).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build_dir="$repo/build"
cmake_flags=()
if [[ ${1:-} == --sanitize ]]; then
  shift
  build_dir="$repo/build-asan"
  # Warnings are errors in the normal build only: GCC 12 raises false -Wmaybe-uninitialized under ASan.
  cmake_flags+=(-DSMC_SANITIZE=address,undefined -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSMC_WERROR=OFF)
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
fi
"$repo/deploy/build.sh" "$build_dir" "${cmake_flags[@]}"
# The server end-to-end tests run under node with pinned npm packages (tests/e2e/node/package-lock.json).
if [[ ! -d "$repo/tests/e2e/node/node_modules" ]]; then
  (cd "$repo/tests/e2e/node" && npm ci --no-audit --no-fund --loglevel=error)
fi
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" --timeout 1200 "$@"
