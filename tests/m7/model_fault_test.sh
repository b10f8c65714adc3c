#!/usr/bin/env bash
# A model reset on the Cortex-M7 is a fault the train hears about (docs/criteria.md 5.5), as on
# x86-64 (tests/monitor/model_fault_test.cpp): the test image derail-m7-model-reset (firmware/m7;
# the core's tick with its test hook, forcing model resets at ticks 400 and 1200, i.e. 2 s and 6 s
# into the run) replays 20 s of straight cruise at 300 km/h, which the product image runs at
# normal throughout. Its output frames must show:
#   - before the first reset: DerailmentStatus at normal, the model_reset flag (DS_Flags bit 3) clear;
#   - on the first reset's tick: DS_Level warning, the flag set, and a DerailmentAlert with DA_Level
#     warning and DA_Reason 6 (model fault) sent on that tick (within one tick);
#   - then back to normal before the second reset (a single reset clears: the flag's second, then
#     the 1 s hold);
#   - from the second reset's tick (4 s after the first, within the 10 s latch) to the end: every
#     status at warning with the flag set, every alert with reason model fault (latched).
#   tests/m7/model_fault_test.sh   (the builds of scripts/m7-replay.sh; DERAIL_M7_NO_BUILD=1 as there)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
input=$root/tests/golden/replay/straight_cruise_300.in.log
work=$(mktemp -d "${TMPDIR:-/tmp}/m7-model-fault.XXXXXX")
trap 'rm -rf "$work"' EXIT

status=0
DERAIL_M7_IMAGE=derail-m7-model-reset "$root/scripts/m7-replay.sh" "$input" "$work/out.log" --name model_reset \
  >"$work/run.txt" 2>&1 || status=$?
if ((status != 0)); then
  echo "model_fault_test: FAIL: the test image exited with $status: $(tail -n 5 "$work/run.txt")" >&2
  exit 1
fi
python3 - "$work/out.log" <<'PY'
import sys
lines = [l.split() for l in open(sys.argv[1]) if l.startswith('(')]
status, alerts = [], {}   # per tick (the status frame's index): (level, model_reset flag)
tick_of_time = {}
for stamp, _, frame in lines:
    ident, data = frame.split('#')
    b = bytes.fromhex(data)
    if ident == '210':                          # DerailmentStatus: DS_Level bits 12..15, DS_Flags 36..47
        tick_of_time[stamp] = len(status)
        status.append((b[1] >> 4, (b[4] >> 7) & 1))
    elif ident == '220':                        # DerailmentAlert: DA_Level 12..15, DA_Reason 36..39
        alerts[tick_of_time[stamp]] = (b[1] >> 4, b[4] >> 4)
first, second = 400 - 1, 1200 - 1               # the 400th and the 1200th tick, counted from 0
errors = []
def check(ok, what):
    if not ok:
        errors.append(what)
check(len(status) > 3000, f"{len(status)} ticks, expected the log's 20 s")
check(all(s == (0, 0) for s in status[200:first]), "not normal with the flag clear before the first reset")
check(status[first] == (2, 1), f"first reset's tick: level/flag {status[first]}, expected warning with the flag")
check(alerts.get(first) == (2, 6), f"first reset's tick: alert {alerts.get(first)}, expected (warning, model fault)")
check(status[first - 1][0] == 0, "warning before the reset")
cleared = next((i for i in range(first, second) if status[i][0] == 0), None)
check(cleared is not None and cleared < second, "a single reset did not clear before the second")
check(all(s == (2, 1) for s in status[second:]), "not warning with the flag from the second reset on (not latched)")
check(alerts.get(second) == (2, 6), f"second reset's tick: alert {alerts.get(second)}")
latched = [a for t, a in alerts.items() if t >= second]
check(len(latched) > 100 and all(a == (2, 6) for a in latched), "the alerts after the second reset are not all model fault")
if errors:
    sys.exit("model_fault_test: FAIL: " + "; ".join(errors))
print(f"model_fault_test: the Cortex-M7 image raises warning, model fault on a forced reset's tick "
      f"(tick {first + 1}), clears {(cleared - first) * 5} ms later, and latches it from a second reset "
      f"4 s after the first (tick {second + 1}) to the end ({len(status)} ticks)")
PY
