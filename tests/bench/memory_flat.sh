#!/usr/bin/env bash
# Memory of a running server over time (issue 7; a benchmark, not a test): starts `stereomocap serve` on a
# loopback port with an MJPEG viewer of the overlay and of the disparity preview (so previews and the full-frame
# disparity run), samples the server's resident memory every 10 s, and compares the resident size at minute 1
# with the one at the end: flat when within 5 %.
# Usage: tests/bench/memory_flat.sh [--binary build/server/stereomocap] [--source SPEC] [--minutes 10]
#                                   [--process-size WxH]
# Exit code: 0 when flat, 1 when it grew (or shrank) by more than 5 %, 2 on a usage or start-up error.
set -euo pipefail

repo="$(cd "$(dirname "$0")/../.." && pwd)"
binary="$repo/build/server/stereomocap"
source_spec="recording:$repo/recordings/sample"
minutes=10
process_size=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --binary) binary="$2"; shift 2 ;;
    --source) source_spec="$2"; shift 2 ;;
    --minutes) minutes="$2"; shift 2 ;;
    --process-size) process_size="$2"; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
if ! awk -v m="$minutes" 'BEGIN { exit !(m > 1) }'; then echo "--minutes must be more than 1" >&2; exit 2; fi

work="$(mktemp -d)"
server_pid=""
viewer_pids=()
cleanup() {
  for pid in "${viewer_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  if [[ -n "$server_pid" ]]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

args=(serve --source "$source_spec" --listen 127.0.0.1:0 --data "$work/data")
[[ -n "$process_size" ]] && args+=(--process-size "$process_size")
"$binary" "${args[@]}" >"$work/out" 2>"$work/err" &
server_pid=$!
port=""
for _ in $(seq 1 100); do
  port="$(sed -n 's|^open http://127\.0\.0\.1:\([0-9]*\)/.*|\1|p' "$work/out")"
  [[ -n "$port" ]] && break
  sleep 0.1
done
if [[ -z "$port" ]]; then echo "server did not start:" >&2; cat "$work/err" >&2; exit 2; fi

for channel in overlay disparity; do
  curl -s -N "http://127.0.0.1:$port/stream/$channel.mjpg" >/dev/null &
  viewer_pids+=($!)
done

rss_mb() { awk '/^VmRSS:/ { printf "%.1f", $2 / 1024 }' "/proc/$server_pid/status"; }
total_s=$(awk -v m="$minutes" 'BEGIN { printf "%d", m * 60 }')
first_mb=""
echo "time_s rss_mb"
for ((t = 10; t <= total_s; t += 10)); do
  sleep 10
  now="$(rss_mb)"
  echo "$t $now"
  [[ $t -eq 60 ]] && first_mb="$now"
done
last_mb="$(rss_mb)"
processed="$(curl -s "http://127.0.0.1:$port/api/v1/status" | sed -n 's/.*"processed":\([0-9]*\).*/\1/p')"
awk -v a="$first_mb" -v b="$last_mb" -v m="$minutes" -v f="$processed" 'BEGIN {
  change = 100 * (b - a) / a
  printf "rss at minute 1: %.1f MB, at minute %s: %.1f MB (%+.2f %%), %s frames processed\n", a, m, b, change, f
  exit (change > 5 || change < -5)
}'
