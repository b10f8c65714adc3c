#!/usr/bin/env bash
# The Cortex-M7 image refuses, at start-up, a curving map or a settings block it cannot trust: it
# writes exactly one frame, a MonitorHealth with MH_Fault (1: curving map rejected, 2:
# configuration rejected) and a valid E2E CRC, stamped at the first tick's time, sends no
# DerailmentStatus and runs no tick, says why on its console (both hashes) and exits 2. Cases: a
# map with one payload byte flipped (content hash mismatch), a map whose inputs hash is not the
# vehicle's (a valid map of another vehicle, as far as the image can tell), a settings block with
# one byte flipped, settings blocks whose carbody mass is patched to 0 and to -29000 kg with the
# content hash recomputed (finite values the old parser took: outside the plausible range). The
# Linux `derail replay` refuses the same maps (exit 2, both hashes named).
#   tests/m7/rejected_map_test.sh   (the builds of scripts/m7-replay.sh; DERAIL_M7_NO_BUILD=1 as there)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
native=${DERAIL_M7_NATIVE_BUILD:-$root/build/release}
input=$root/tests/golden/replay/straight_cruise_300.in.log
work=$(mktemp -d "${TMPDIR:-/tmp}/m7-rejected.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "rejected_map_test: FAIL: $*" >&2; failures=$((failures + 1)); }

# A short input (the first second) is enough: nothing may tick anyway.
head -n 400 "$input" >"$work/in.log"
# The maps and the settings block, damaged.
if [[ ${DERAIL_M7_NO_BUILD:-0} != 1 ]]; then
  cmake --build "$native" -j "${DERAIL_M7_JOBS:-2}" --target derail >/dev/null
fi
map=$native/firmware/monitor/builtin/default.map
"$native/bin/derail" config export --out "$work/good.settings" >/dev/null
python3 - "$map" "$work/good.settings" "$work" <<'EOF'
import sys
map_path, settings_path, work = sys.argv[1:4]
m = bytearray(open(map_path, 'rb').read())
bad = bytearray(m); bad[40 + 1000] ^= 0x01            # a payload byte: the content hash no longer matches
open(f'{work}/payload.map', 'wb').write(bad)
bad = bytearray(m); bad[24] ^= 0x01                   # the inputs hash (header bytes 24..31)
open(f'{work}/inputs.map', 'wb').write(bad)
s = bytearray(open(settings_path, 'rb').read())
s[32 + 100] ^= 0x01                                   # a payload byte of the settings block
open(f'{work}/payload.settings', 'wb').write(s)
# The carbody mass (the payload's first vehicle value, after the u32 flags) patched, and the
# content hash (FNV-1a 64 of the payload, header bytes 24..31) recomputed: a block as an attacker
# who knows the format writes it.
import struct
for name, mass in (('mass_zero', 0.0), ('mass_negative', -29000.0)):
    s = bytearray(open(settings_path, 'rb').read())
    s[36:44] = struct.pack('<d', mass)
    h = 0xcbf29ce484222325
    for b in s[32:]:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    s[24:32] = struct.pack('<Q', h)
    open(f'{work}/{name}.settings', 'wb').write(s)
EOF

# expect_refused NAME FAULT CONSOLE_REGEX M7_REPLAY_ARGS...
expect_refused() {
  local name=$1 fault=$2 regex=$3
  shift 3
  local status=0
  "$root/scripts/m7-replay.sh" "$work/in.log" "$work/$name.out.log" --name "$name" "$@" >"$work/$name.txt" 2>&1 || status=$?
  ((status == 2)) || fail "$name: exit status $status, expected 2: $(tail -n 3 "$work/$name.txt")"
  grep -Eq "$regex" "$work/$name.txt" || fail "$name: the image did not say why ('$regex'): $(cat "$work/$name.txt")"
  grep -q "no tick" "$work/$name.txt" || fail "$name: the image did not say it ran no tick"
  python3 - "$work/in.log" "$work/$name.out.log" "$fault" <<'EOF' || fail "$name: the output log is not the one fault frame"
import sys
inp, out, fault = sys.argv[1], sys.argv[2], int(sys.argv[3])
first = next(l for l in open(inp) if l.startswith('('))
stamp, iface = first.split()[0], first.split()[1]
lines = open(out).read().splitlines()
# CRC-8H2F (poly 0x2F, init 0xFF, xorout 0xFF) over bytes 1..7, then the Data ID 0xB0 of MonitorHealth.
data = [0, fault << 4, 0, 0, 0, 0, 0, 0]
reg = 0xFF
for b in data[1:] + [0xB0]:
    reg ^= b
    for _ in range(8):
        reg = ((reg << 1) ^ 0x2F) & 0xFF if reg & 0x80 else (reg << 1) & 0xFF
data[0] = reg ^ 0xFF
want = f"{stamp} {iface} 230#" + ''.join(f'{b:02X}' for b in data)
if lines != [want]:
    sys.exit(f"expected exactly [{want}], got {lines[:3]} ({len(lines)} lines)")
EOF
}

expect_refused payload_map 1 'curving map rejected: map map.bin: damaged \(content hash mismatch\): its header says content hash [0-9a-f]{16}, its payload hashes to [0-9a-f]{16}' --settings "$work/good.settings" --map "$work/payload.map"
expect_refused inputs_map 1 'curving map rejected: map map.bin: built from other inputs.*hash [0-9a-f]{16}.*give [0-9a-f]{16}' --settings "$work/good.settings" --map "$work/inputs.map"
expect_refused damaged_settings 2 'configuration rejected: settings settings.bin: damaged \(content hash mismatch\)' --settings "$work/payload.settings"
for m in mass_zero mass_negative; do
  expect_refused "$m" 2 'configuration rejected: settings settings.bin: a value no configuration can have: carbody_mass_kg: outside the plausible range \[1000, 200000\] kg' --settings "$work/$m.settings"
done

# The image accepts the undamaged ones (the test's own control): it ticks.
if ! "$root/scripts/m7-replay.sh" "$work/in.log" "$work/good.out.log" --name control --settings "$work/good.settings" --map "$map" >"$work/control.txt" 2>&1; then
  fail "control: the undamaged map and settings were refused: $(cat "$work/control.txt")"
fi
grep -q ' ticks;' "$work/control.txt" || fail "control: no summary: $(cat "$work/control.txt")"

# Linux keeps refusing such maps: exit 2, both hashes named.
for m in payload inputs; do
  status=0
  "$native/bin/derail" replay "$work/in.log" --map "$work/$m.map" --quiet >/dev/null 2>"$work/linux_$m.txt" || status=$?
  ((status == 2)) || fail "derail replay --map $m.map: exit status $status, expected 2"
  [[ $(grep -Eo '[0-9a-f]{16}' "$work/linux_$m.txt" | sort -u | wc -l) -ge 2 ]] ||
    fail "derail replay --map $m.map: the error does not name both hashes: $(cat "$work/linux_$m.txt")"
done

if ((failures)); then
  echo "rejected_map_test: $failures failure(s)" >&2
  exit 1
fi
echo "rejected_map_test: the image refuses a damaged map, a map of other inputs, a damaged settings block and settings blocks with an implausible carbody mass (0, -29000 kg) with one MonitorHealth (MH_Fault) and no tick"
