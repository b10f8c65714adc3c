#!/usr/bin/env bash
# A two-channel pair (docs/safety.md) across targets, the step of scripts/cross-check.sh that runs it:
#   scripts/cross-check-pair.sh X86_DERAIL A64_DERAIL M7_BUILD RUN...
#   RUN = NAME|INPUT|CONFIG|ALONE_TICKS   (CONFIG may be empty; ALONE_TICKS: the image's per-tick
#         counts of the same input alone, scripts/m7-replay.sh --ticks, or empty)
# For each run, in M7_BUILD/pair:
#  - channel a (the master) on x86-64: `derail replay INPUT --channel a --out NAME.a.log`;
#  - the checker's bus: INPUT and NAME.a.log merged by time (sort -s: an input before a master's
#    frame of the same microsecond), NAME.merged.log;
#  - channel b (the checker) on it on x86-64, on aarch64 (A64_DERAIL: the cross-built derail under
#    qemu-aarch64) and on the Cortex-M7 image (scripts/m7-replay.sh --channel b): the three output
#    logs byte for byte equal, the two derail timelines too, and the pair line (x86-64's and the
#    image's, word for word the same) saying agree with every tick agreed;
#  - the image as channel a on INPUT: byte for byte x86-64's NAME.a.log;
#  - the image's instructions per tick alone (ALONE_TICKS), as checker and as master.
# Exits 1 on any mismatch, naming it. Environment: as scripts/m7-replay.sh (DERAIL_M7_BUILD is
# M7_BUILD here; DERAIL_M7_NATIVE_BUILD, DERAIL_M7_NO_BUILD).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
(($# >= 4)) || { echo "usage: scripts/cross-check-pair.sh X86_DERAIL A64_DERAIL M7_BUILD NAME|INPUT|CONFIG|ALONE_TICKS..." >&2; exit 1; }
x86_derail=$1 a64_derail=$2 m7=$3
shift 3
export DERAIL_M7_BUILD=$m7
out=$m7/pair
mkdir -p "$out"
failures=0
fail() {
  echo "cross-check-pair: MISMATCH: $*" >&2
  failures=$((failures + 1))
}
same_bytes() {  # same_bytes WHAT A B
  cmp -s "$2" "$3" || fail "$1: $2 differs from $3 ($(cmp "$2" "$3" 2>&1 | head -n1))"
}
# "pair: channel b (checker): R records received, S sent, A ticks agreed, agree; ..." and the
# summary's ticks: every tick the checker ran agreed.
all_agreed() {  # all_agreed WHAT TIMELINE
  local pair ticks received agreed
  pair=$(grep '^pair: ' "$2" || true)
  ticks=$(sed -n 's/^summary: \([0-9]*\) ticks,.*/\1/p' "$2")
  received=$(sed -n 's/.*: \([0-9]*\) records received,.*/\1/p' <<<"$pair")
  agreed=$(sed -n 's/.* \([0-9]*\) ticks agreed, agree;.*/\1/p' <<<"$pair")
  [[ -n $agreed && $agreed == "$ticks" && $received == "$ticks" ]] ||
    fail "$1: not every tick agreed (${ticks:-?} ticks): ${pair:-no pair line}"
}

for run in "$@"; do
  IFS='|' read -r name input config alone_ticks <<<"$run"
  conf=()
  [[ -z $config ]] || conf=(--config "$config")
  p=$out/$name
  rm -f "$p".*
  failures_before=$failures
  "$x86_derail" replay "$input" "${conf[@]}" --channel a --out "$p.a.log" >"$p.a.timeline.txt" ||
    { fail "$name: x86-64 derail replay --channel a exited with $?"; continue; }
  sort -s -k1,1 "$input" "$p.a.log" >"$p.merged.log"
  "$x86_derail" replay "$p.merged.log" "${conf[@]}" --channel b --out "$p.b.x86_64.log" >"$p.b.x86_64.timeline.txt" ||
    { fail "$name: x86-64 derail replay --channel b exited with $?"; continue; }
  # The emulated runs, each one thread, at once: aarch64 b, Cortex-M7 b and a.
  ( status=0
    "$a64_derail" replay "$p.merged.log" "${conf[@]}" --channel b --out "$p.b.aarch64.log" \
      >"$p.b.aarch64.timeline.txt" || status=$?
    echo "$status" >"$p.b.aarch64.status" ) &
  for channel in b a; do
    in_log=$p.merged.log
    [[ $channel == b ]] || in_log=$input
    ( status=0
      "$root/scripts/m7-replay.sh" "$in_log" "$p.$channel.m7.log" "${conf[@]}" --channel "$channel" --name "$name.$channel" \
        --ticks "$p.$channel.m7.ticks.bin" >"$p.$channel.m7.txt" 2>&1 || status=$?
      echo "$status" >"$p.$channel.m7.status" ) &
  done
  wait
  a64_status=$(cat "$p.b.aarch64.status")
  [[ $a64_status == 0 ]] || fail "$name: aarch64 derail replay --channel b exited with $a64_status"
  for channel in b a; do
    status=$(cat "$p.$channel.m7.status")
    [[ $status == 0 ]] || fail "$name: Cortex-M7 channel $channel exited with $status: $(tail -n 3 "$p.$channel.m7.txt")"
  done
  all_agreed "$name: x86-64 channel b" "$p.b.x86_64.timeline.txt"
  same_bytes "$name: channel b output, aarch64 vs x86-64" "$p.b.aarch64.log" "$p.b.x86_64.log"
  same_bytes "$name: channel b timeline, aarch64 vs x86-64" "$p.b.aarch64.timeline.txt" "$p.b.x86_64.timeline.txt"
  same_bytes "$name: channel b output, Cortex-M7 vs x86-64" "$p.b.m7.log" "$p.b.x86_64.log"
  same_bytes "$name: channel a output, Cortex-M7 vs x86-64" "$p.a.m7.log" "$p.a.log"
  for channel in b a; do
    timeline=$p.b.x86_64.timeline.txt
    [[ $channel == b ]] || timeline=$p.a.timeline.txt
    want=$(grep '^pair: ' "$timeline" || true)
    got=$(sed -n "s/^m7-replay $name\\.$channel: //p" "$p.$channel.m7.txt" | grep '^pair: ' || true)
    [[ $got == "$want" ]] || fail "$name: Cortex-M7 channel $channel's pair line '$got', x86-64's '$want'"
  done
  echo "$name: $(grep '^pair: ' "$p.b.x86_64.timeline.txt")"
  ((failures == failures_before)) &&
    echo "$name: channel b byte for byte on x86-64, aarch64 and Cortex-M7 ($(wc -l <"$p.b.x86_64.log") frames);" \
    "channel a on Cortex-M7 byte for byte x86-64's ($(wc -l <"$p.a.log") frames)"
  # Instructions per tick as scripts/m7-replay.sh counts them (the tick and the frames' decoding,
  # without the log port's text work): alone, as checker, as master.
  python3 - "$name" "$alone_ticks" "$p.b.m7.ticks.bin" "$p.a.m7.ticks.bin" <<'EOF'
import math, os, struct, sys
name, files = sys.argv[1], sys.argv[2:]
def per_tick(path):
    if not path or not os.path.exists(path):
        return None
    data = open(path, 'rb').read()
    return sorted(40 * (s - p + r - n) for s, p, r, n in (struct.unpack_from('<4I', data, 16 * i) for i in range(len(data) // 16)))
rank = lambda xs, q: xs[max(0, math.ceil(q * len(xs)) - 1)]
runs = [(label, per_tick(f)) for label, f in zip(('alone', 'checker', 'master'), files)]
base = runs[0][1]
for label, xs in runs:
    if xs is None:
        print(f"{name}: Cortex-M7 {label}: no per-tick counts")
        continue
    text = f"{name}: Cortex-M7 {label:7s} instructions per tick p50 {rank(xs, .5)} p99 {rank(xs, .99)} max {xs[-1]} mean {sum(xs) / len(xs):.0f}"
    if base is not None and xs is not base:
        extra = sum(xs) / len(xs) - sum(base) / len(base)
        text += f" ({extra:+.0f} a tick on the mean, {100 * extra / (sum(base) / len(base)):+.1f} %)"
    print(text)
EOF
done
((failures == 0)) || { echo "cross-check-pair: $failures mismatch(es)" >&2; exit 1; }
echo "cross-check-pair: channel b bit for bit on x86-64, aarch64 and Cortex-M7, every tick agreed; channel a on Cortex-M7 bit for bit x86-64's"
