#!/usr/bin/env bash
# The replay over hours of driving: generates HOURS of recorded inputs (tests/monitor/make_long_log:
# VehicleMotion 100 Hz, TrackGeometry 20 Hz, TrackPreview 10 Hz, a route of straights and curves at
# 200 km/h), replays it with `derail replay --quiet --out` under GNU time, and prints the log's size,
# the peak resident memory, the wall time and the ticks per second.
#
#   scripts/long-replay.sh HOURS [--derail BIN] [--make-log BIN] [--max-rss-mb MB] [--work DIR] [--keep]
#
#   --derail, --make-log  the binaries (default: build/release/bin/derail, build/release/tests/monitor/make_long_log)
#   --max-rss-mb MB       exit 1 when the replay's peak resident memory exceeds MB (a test's bound)
#   --work DIR            where the logs go (default: a temporary directory, removed unless --keep)
# Exit status 0; 1 over the bound or when a step fails; 2 bad usage.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
usage() { sed -n '2,12p' "$0" >&2; exit 2; }
(($#)) || usage
hours=$1
shift
derail=$root/build/release/bin/derail make_log=$root/build/release/tests/monitor/make_long_log
max_rss_mb="" work="" keep=0
while (($#)); do
  case $1 in
    --derail) derail=$2; shift 2 ;;
    --make-log) make_log=$2; shift 2 ;;
    --max-rss-mb) max_rss_mb=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    *) usage ;;
  esac
done
[[ -x /usr/bin/time ]] || { echo "long-replay: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
if [[ -z $work ]]; then
  work=$(mktemp -d "${TMPDIR:-/tmp}/long-replay.XXXXXX")
  ((keep)) || trap 'rm -rf "$work"' EXIT
else
  mkdir -p "$work"
fi
"$make_log" "$hours" "$work/in.log" >/dev/null
/usr/bin/time -v "$derail" replay "$work/in.log" --quiet --out "$work/out.log" 2>"$work/time.txt" ||
  { cat "$work/time.txt" >&2; echo "long-replay: derail replay failed" >&2; exit 1; }
rss_kb=$(sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): //p' "$work/time.txt")
wall=$(sed -n 's/^[[:space:]]*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time.txt")
seconds=$(awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; print s }' <<<"$wall")
ticks=$(awk -v h="$hours" 'BEGIN { printf "%d", h * 3600 * 200 }')
in_mb=$(du -m "$work/in.log" | cut -f1)
out_mb=$(du -m "$work/out.log" | cut -f1)
awk -v h="$hours" -v in_mb="$in_mb" -v out_mb="$out_mb" -v rss="$rss_kb" -v s="$seconds" -v t="$ticks" 'BEGIN {
  printf "long-replay: %g h of inputs (%d MB) -> %d MB of output in %.1f s: %.0f ticks/s (%.1f x real time), peak resident %.1f MB\n",
         h, in_mb, out_mb, s, t / s, t / s / 200, rss / 1024 }'
if [[ -n $max_rss_mb ]] && ((rss_kb > max_rss_mb * 1024)); then
  echo "long-replay: peak resident memory $((rss_kb / 1024)) MB exceeds the bound of $max_rss_mb MB" >&2
  exit 1
fi
