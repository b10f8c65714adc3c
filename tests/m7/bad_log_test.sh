#!/usr/bin/env bash
# The Cortex-M7 image refuses the input logs `derail replay` refuses, with the same words: for each
# bad log, both exit 2 and name the file as given, the line and the reason, and the script never
# ends in a traceback. Cases: a timestamp earlier than the one before it (a clock step), a
# malformed line, a log with no frame.
#   tests/m7/bad_log_test.sh   (the builds of scripts/m7-replay.sh; DERAIL_M7_NO_BUILD=1 as there)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
native=${DERAIL_M7_NATIVE_BUILD:-$root/build/release}
work=$(mktemp -d "${TMPDIR:-/tmp}/m7-bad-log.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "bad_log_test: FAIL: $*" >&2; failures=$((failures + 1)); }

cd "$work"
printf '(1.000000) can0 123#00\n(0.500000) can0 123#00\n' >backwards.log
printf '(1.000000) can0 123#00\n(1.100000) can0 123#0\n' >odd_digits.log
printf '\n  \n' >no_frames.log
for log in backwards odd_digits no_frames; do
  host_status=0 m7_status=0
  "$native/bin/derail" replay "$log.log" --quiet >/dev/null 2>"$log.host.txt" || host_status=$?
  "$root/scripts/m7-replay.sh" "$log.log" "$log.out.log" >/dev/null 2>"$log.m7.txt" || m7_status=$?
  ((host_status == 2)) || fail "$log: derail replay exited $host_status, expected 2"
  ((m7_status == 2)) || fail "$log: m7-replay exited $m7_status, expected 2: $(cat "$log.m7.txt")"
  ! grep -q Traceback "$log.m7.txt" || fail "$log: m7-replay ended in a traceback: $(cat "$log.m7.txt")"
  host=$(sed -n 's/^derail replay: //p' "$log.host.txt" | head -n 1)
  m7=$(sed -n 's/^m7-replay: //p' "$log.m7.txt" | head -n 1)
  [[ -n $host && $host == "$m7" ]] || fail "$log: the messages differ: derail replay '$host', m7-replay '$m7'"
done
grep -q "backwards.log: line 2: timestamp earlier than the previous frame's" backwards.host.txt ||
  fail "backwards: the message does not name the line: $(cat backwards.host.txt)"

if ((failures)); then
  echo "bad_log_test: $failures failure(s)" >&2
  exit 1
fi
echo "bad_log_test: the image and derail replay refuse a backward timestamp, a malformed line and a log without frames alike (exit 2, the same message)"
