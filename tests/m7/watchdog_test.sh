#!/usr/bin/env bash
# The Cortex-M7 image's watchdog (firmware/m7/README.md, "The watchdog"): the board's CMSDK APB
# watchdog, loaded with 1.5 tick periods (7.5 ms, 187 500 counts of 25 MHz), kicked once per
# completed tick. Three runs of 20 s of straight cruise at 300 km/h:
#   - derail-m7: the output log equals the committed golden byte for byte and the console reports
#     no missed deadline (a sound run never lets the watchdog expire);
#   - derail-m7-watchdog-stall, tick 2000 spinning 8.5 ms of virtual time (past the first timeout,
#     before the second): the image goes on to the end, its console reports 1 missed deadline, and
#     the output differs from the golden only in the MonitorHealth frames from the stall on, each
#     with MH_Fault 4 (tick deadline missed) and a valid E2E CRC; those before it carry 0;
#   - the same image, tick 2000 spinning 16 ms (past the second timeout) with -no-reboot: the
#     watchdog resets the board, so the emulator stops without the image's summary line.
#   tests/m7/watchdog_test.sh   (the Cortex-M7 build of scripts/m7-replay.sh: DERAIL_M7_BUILD)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
m7=$(cd "${DERAIL_M7_BUILD:-$root/build/cross-m7}" && pwd)
input=$root/tests/golden/replay/straight_cruise_300.in.log
golden=$root/tests/golden/replay/straight_cruise_300.out.log
work=$(mktemp -d "${TMPDIR:-/tmp}/m7-watchdog.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "watchdog_test: FAIL: $*" >&2; failures=$((failures + 1)); }
ln -s "$input" "$work/in.log"
run() {  # IMAGE NAME ARGS [QEMU ARGS...]: the console in NAME.txt, the status echoed
  local image=$1 name=$2 args=$3 status=0
  shift 3
  (cd "$work" && timeout 300 qemu-system-arm -M mps2-an500 -nographic -semihosting -icount shift=0 "$@" \
    -kernel "$m7/firmware/m7/$image.elf" -append "in=in.log out=$name.log $args" </dev/null >"$name.txt" 2>&1) ||
    status=$?
  echo "$status"
}

status=$(run derail-m7 normal "")
((status == 0)) || fail "derail-m7 exited with $status: $(tail -n 3 "$work/normal.txt")"
cmp -s "$work/normal.log" "$golden" || fail "derail-m7's output log differs from the committed golden"
! grep -q 'watchdog' "$work/normal.txt" || fail "derail-m7 reports a missed deadline: $(grep watchdog "$work/normal.txt")"

status=$(run derail-m7-watchdog-stall stall "stall=2000 stall_us=8500")
((status == 0)) || fail "the stalled run exited with $status: $(tail -n 3 "$work/stall.txt")"
grep -q '^derail-m7: watchdog: 1 tick(s) missed the deadline' "$work/stall.txt" ||
  fail "the stalled run's console does not report 1 missed deadline: $(tail -n 2 "$work/stall.txt")"
grep -q '^derail-m7: 4002 ticks' "$work/stall.txt" || fail "the stalled run did not run to its end"
python3 - "$work/stall.log" "$golden" <<'PY' || fail "the stalled run's output is not the golden with MH_Fault 4 from the stall on"
import sys
got, want = (open(p).read().splitlines() for p in sys.argv[1:3])
if len(got) != len(want):
    sys.exit(f"{len(got)} lines, the golden has {len(want)}")
stall_s = 1700000000 + 2000 * 0.005            # tick 2000's time: the log starts at 1700000000 s
def crc_ok(b):  # CRC-8H2F over bytes 1..7 and MonitorHealth's Data ID 0xB0
    reg = 0xFF
    for x in list(b[1:]) + [0xB0]:
        reg ^= x
        for _ in range(8):
            reg = ((reg << 1) ^ 0x2F) & 0xFF if reg & 0x80 else (reg << 1) & 0xFF
    return b[0] == reg ^ 0xFF
health_before = health_after = 0
for g, w in zip(got, want):
    stamp, _, frame = g.split()
    ident, data = frame.split('#')
    if ident != '230':
        if g != w:
            sys.exit(f"a frame other than MonitorHealth differs: {g} / {w}")
        continue
    b = bytes.fromhex(data)
    fault = b[1] >> 4
    if float(stamp[1:-1]) < stall_s:
        if g != w or fault != 0:
            sys.exit(f"a health frame before the stall differs or carries a fault: {g}")
        health_before += 1
    else:
        if fault != 4 or not crc_ok(b):
            sys.exit(f"a health frame after the stall: MH_Fault {fault} (CRC {'ok' if crc_ok(b) else 'bad'}): {g}")
        health_after += 1
if health_before < 5 or health_after < 5:
    sys.exit(f"{health_before} health frames before the stall, {health_after} after: too few to tell")
print(f"watchdog_test: {health_before} health frames before the stall with MH_Fault 0, {health_after} after with 4")
PY

status=$(run derail-m7-watchdog-stall reset "stall=2000 stall_us=16000" -no-reboot)
((status == 0)) || fail "the run stalled past the second timeout: the emulator exited with $status, expected 0 (reset, -no-reboot)"
! grep -q '^derail-m7: 4002 ticks' "$work/reset.txt" || fail "the run stalled past the second timeout was not reset"

((failures == 0)) || exit 1
echo "watchdog_test: a sound run never trips the watchdog (output byte for byte the golden); a tick stalled 8.5 ms is reported (MH_Fault 4 from then on, the run goes on); one stalled 16 ms resets the board"
