#!/usr/bin/env python3
"""The replay of a curve whose track quality class switches on the bus (quality_switch_curve_180:
german-low, then german-high from 25 s on, the geometry unchanged) shows the switch where it
happens: in the timeline, one line marked "<- class change" whose class column turns from
german-low to german-high and whose advisory ("safe", the curve under the train) drops at that tick; in the output log,
TrackQualityInForce (0x232) with the new class and QF_FromBus at that tick's time, and
DA_SafeSpeedKmh of DerailmentAlert (0x220) at the old value before it and the new one from the
first alert after it.

  check_quality_switch.py INPUT.log TIMELINE.txt OUTPUT.log
"""
import re
import sys

LINE = re.compile(r"^\s*(?P<t>\d+\.\d+) s .* class (?P<cls>\S+(?: not held: envelope)?)\s+safe\s+(?P<safe>\d+\.\d) km/h")
FRAME = re.compile(r"^\((?P<sec>\d+)\.(?P<usec>\d{6})\) \S+ (?P<id>[0-9A-Fa-f]{3})#(?P<data>[0-9A-Fa-f]{16})$")


def fail(why):
    print(f"check_quality_switch: FAIL: {why}", file=sys.stderr)
    sys.exit(1)


def frames(path):
    out = []
    with open(path) as f:
        for line in f:
            m = FRAME.match(line.strip())
            if m:
                t_us = int(m["sec"]) * 1_000_000 + int(m["usec"])
                out.append((t_us, int(m["id"], 16), bytes.fromhex(m["data"])))
    return out


def main():
    if len(sys.argv) != 4:
        fail(__doc__)
    inputs, timeline_path, output = sys.argv[1:4]
    first_input_us = frames(inputs)[0][0]
    rows = []
    with open(timeline_path) as f:
        for line in f:
            m = LINE.match(line)
            if m:
                rows.append((float(m["t"]), m["cls"], float(m["safe"]), line.rstrip()))
    if not rows:
        fail(f"{timeline_path}: no timeline lines with a class column")
    changes = [i for i, r in enumerate(rows) if r[3].endswith("class change")]
    if len(changes) != 1:
        fail(f"{timeline_path}: {len(changes)} lines marked as a class change, expected 1")
    i = changes[0]
    before, at = rows[i - 1], rows[i]
    if any(r[1] != "german-low" for r in rows[:i]) or any(r[1] != "german-high" for r in rows[i:]):
        fail(f"{timeline_path}: the class column must read german-low before line {i} and german-high from it")
    if not 24.99 < at[0] < 25.02:
        fail(f"{timeline_path}: the class changes at {at[0]} s, the log switches it at 25.003 s")
    if not at[2] < before[2] - 10.0:
        fail(f"{timeline_path}: the advisory must drop at the switch: {before[2]} km/h before, {at[2]} km/h at it")
    for r in (before, at):
        if "(geometry under the train)" not in r[3]:
            fail(f"{timeline_path}: the curve under the train must limit the advisory on both sides of the switch:\n{r[3]}")
    if "R     1500" not in before[3] or "R     1500" not in at[3]:
        fail(f"{timeline_path}: the switch must happen inside R 1500 m:\n{before[3]}\n{at[3]}")

    switch_us = first_input_us + round(at[0] * 1e6)
    out = frames(output)
    quality = [(t, d) for t, i_, d in out if i_ == 0x232]
    first_high = next(((t, d) for t, d in quality if d[2] == 2), None)
    if first_high is None:
        fail(f"{output}: no TrackQualityInForce with QF_Class 2 (german-high)")
    if abs(first_high[0] - switch_us) > 1:
        fail(f"{output}: TrackQualityInForce turns german-high at {first_high[0]} us, the switch tick is at {switch_us} us")
    if not first_high[1][1] & 0x10 or first_high[1][1] & 0x20:
        fail(f"{output}: at the switch QF_FromBus must be 1 and QF_NotHeld 0 (byte 1 = {first_high[1][1]:#04x})")
    alerts = [(t, ((d[6] | d[7] << 8) & 0x1FFF) / 10.0) for t, i_, d in out if i_ == 0x220]
    last_before = [s for t, s in alerts if t < switch_us][-1]
    first_after = next(s for t, s in alerts if t >= switch_us)
    if abs(last_before - before[2]) > 0.051 or abs(first_after - at[2]) > 0.051:
        fail(f"{output}: DA_SafeSpeedKmh {last_before} before and {first_after} after the switch; the timeline says "
             f"{before[2]} and {at[2]}")
    print(f"check_quality_switch: the class turns german-low -> german-high at {at[0]:.3f} s, DA_SafeSpeedKmh "
          f"{before[2]:.1f} -> {at[2]:.1f} km/h; TrackQualityInForce at the switch tick")


if __name__ == "__main__":
    main()
