#!/usr/bin/env python3
"""Where a Cortex-M7 tick's instructions go, and what they would cost at 600 MHz.

usage: insn_profile.py ELF RUN_PROFILE START_PROFILE TICKS.bin [--name NAME]

RUN_PROFILE is insn_profile_plugin's output for a replay, START_PROFILE the same for a replay of a
one-frame log (the start-up and two ticks): their difference is the ticks alone. TICKS.bin is the
run's per-tick counts (derail-m7's ticks= file). Prints the instructions per tick by part of the
tick (functions grouped by what they do), by instruction class, the hot code's size, and the cycle
estimate of the worst tick under the cycle costs of COSTS (an optimistic and a pessimistic column).
"""
import argparse
import bisect
import collections
import math
import re
import struct
import subprocess

# Parts of the tick, by the demangled function name (first match wins).
PARTS = [
    ("model: derivative (4n + 1 a tick, n RK4 sub-steps: body forces, 8 wheels' contact)",
     r"VehicleDynamics::derivative|wheelset_contact|pose_of|bump_stop_force|hertz|heuristic_creep|kalker|creep|flange|"
     r"deterministic_|suspension|TrackPoint|WheelsetMotion|lookup_wheel_patches|wheel_approach|wheel_normal|"
     r"normal_forces|patches_and_spin|saturate|wheelset_forces"),
    ("model: step (RK4 sums, state checks, outputs)", r"derail::model::"),
    ("C library helpers (memset, memcpy, frexp/ldexp/scalbn, finite, 64-bit soft ops)",
     r"^(memset|memcpy|memmove|frexp|ldexp|scalbn|finite|__aeabi_|__fix|__float|__udiv|__div|__mul|__ashl|__lshr|copysign|sqrt|"
     r"__ieee754|nan|fabs)"),
    ("decode and E2E (the frames received)", r"InputDecoder|E2eReceiver|can::decode|decode_frame|raw_to_physical|unpack_bits|"
     r"Monitor::receive|InputState::on_"),
    ("encode (the frames sent)", r"OutputFrames|can::encode|encode_frame|physical_to_raw|pack_bits|crc8|start_up_fault"),
    ("Y/Q processing", r"DqProcessor"),
    ("the criteria (both force samples)", r"CriteriaEvaluator|SampleRing"),
    ("alerts", r"AlertLogic|nadal|critical_dq_limit"),
    ("prediction ahead (curving map)", r"PredictionAhead|CurvingMap|cant_angle"),
    ("track follower and inputs", r"TrackFollower|InputState"),
    ("monitor tick and loop body", r"Monitor::tick|MonitorLoop|VirtualTickClock|TimedPort|TimedReceiver"),
    ("log port (candump text, semihosting: the test port's own work)", r"candump::|log_port::|StreamedLogSource|HostFile|"
     r"semihosting|LogCanPort"),
]

# Cycles per instruction class on a Cortex-M7 at 600 MHz, code and data in tightly coupled memory
# (ITCM, DTCM: no wait states). Optimistic: the issue cost alone; pessimistic: every result waited
# for (a dependent instruction follows each). Double precision goes down the FPU's single port in
# two passes (2 cycles); results are ready after 4 (add), 7 (multiply), 11 (multiply-accumulate,
# chained, not fused); divide and square root iterate for about 30 cycles without pipelining.
COSTS = {
    "integer ALU": (1, 1),
    "integer load/store": (1, 2),
    "branch": (1.5, 3),
    "FP load/store": (1, 2),
    "FP register move": (1, 2),
    "DP add/sub/compare/convert": (2, 4),
    "DP multiply": (2, 7),
    "DP multiply-accumulate": (4, 11),
    "DP divide/square root": (30, 30),
}


def klass(mnemonic):
    m = mnemonic
    if m in ("vdiv.f64", "vsqrt.f64"):
        return "DP divide/square root"
    if m.endswith(".f64") and m.startswith(("vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vfnma", "vfnms")):
        return "DP multiply-accumulate"
    if m.endswith(".f64") and m.startswith(("vmul", "vnmul")):
        return "DP multiply"
    if m.startswith(("vldr", "vstr", "vldm", "vstm", "vpush", "vpop")):
        return "FP load/store"
    if m.startswith(("vmov", "vmrs", "vmsr")) and not m.endswith(".f64"):
        return "FP register move"
    if m.startswith("v"):
        return "DP add/sub/compare/convert"
    if m.startswith(("ldr", "str", "ldm", "stm", "push", "pop", "ldrex", "strex")):
        return "integer load/store"
    if re.match(r"^(b|bl|blx|bx|cbz|cbnz|tbb|tbh)(eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al)?(\.w|\.n)?$", m):
        return "branch"
    return "integer ALU"


def load(path):
    d = {}
    for line in open(path):
        pc, n, dis = line.rstrip("\n").split(" ", 2)
        d[int(pc, 16)] = (int(n), dis)
    return d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("elf")
    ap.add_argument("run")
    ap.add_argument("start")
    ap.add_argument("ticks")
    ap.add_argument("--name", default="")
    a = ap.parse_args()

    syms = []
    nm = subprocess.run(["arm-none-eabi-nm", "-S", "-C", "--defined-only", a.elf], capture_output=True, text=True, check=True)
    for line in nm.stdout.splitlines():
        p = line.split(None, 3)
        if len(p) == 4 and p[2] in "TtWw":
            syms.append((int(p[0], 16) & ~1, int(p[1], 16), p[3]))
    syms.sort()
    starts = [s[0] for s in syms]

    def function(pc):
        i = bisect.bisect_right(starts, pc) - 1
        return syms[i] if i >= 0 and pc < syms[i][0] + syms[i][1] else (pc, 0, "?")

    data = open(a.ticks, "rb").read()
    records = [struct.unpack_from("<4I", data, 16 * i) for i in range(len(data) // 16)]
    ticks = len(records)
    monitor = sorted(40 * (s - p + r - d) for s, p, r, d in records)
    whole = [40 * s for s, _, _, _ in records]
    run, start = load(a.run), load(a.start)
    # The start-up profile ran two ticks: take them back out with the start-up.
    per_pc = {pc: n - start.get(pc, (0, ""))[0] for pc, (n, _) in run.items()}
    tick_instructions = sum(per_pc.values())
    total_ticks = ticks - 2 if ticks > 2 else ticks
    parts, classes, functions = collections.Counter(), collections.Counter(), collections.Counter()
    for pc, n in per_pc.items():
        if n <= 0:
            continue
        f = function(pc)
        functions[f] += n
        name = f[2]
        parts[next((label for label, rx in PARTS if re.search(rx, name)), "other")] += n
        classes[klass(run[pc][1].split()[0])] += n

    title = a.name or a.run
    print(f"== {title}: {ticks} ticks; instructions per tick (the monitor, without the log port) "
          f"p50 {monitor[(ticks - 1) // 2]} p99 {monitor[max(0, math.ceil(.99 * ticks) - 1)]} max {monitor[-1]}")
    mean = tick_instructions / total_ticks
    print(f"-- by part of the tick (mean over the run, {mean:.0f} instructions a tick with the log port)")
    for label, n in parts.most_common():
        print(f"  {n / total_ticks:9.0f}  {100 * n / tick_instructions:5.1f} %  {label}")
    print("-- by instruction class, and the cycles they cost (optimistic / pessimistic)")
    cyc = [0.0, 0.0]
    for c, n in classes.most_common():
        lo, hi = COSTS[c]
        cyc[0] += n * lo
        cyc[1] += n * hi
        print(f"  {n / total_ticks:9.0f}  {100 * n / tick_instructions:5.1f} %  {c:28s} {lo:>4} / {hi:<4} cycles")
    cpi = (cyc[0] / tick_instructions, cyc[1] / tick_instructions)
    worst = monitor[-1]
    print(f"-- cycles per instruction for this mix: {cpi[0]:.2f} optimistic, {cpi[1]:.2f} pessimistic")
    for label, cpi_x in (("optimistic", cpi[0]), ("pessimistic", cpi[1])):
        t_ms = worst * cpi_x / 600e6 * 1e3
        print(f"   worst tick {worst} instructions x {cpi_x:.2f} = {worst * cpi_x / 1e6:.2f} Mcycles: {t_ms:.2f} ms at 600 MHz, "
              f"{100 * t_ms / 5.0:.0f} % of the 5 ms period ({label})")
    hot = [f for f, n in functions.most_common() if n / tick_instructions > 0.0005]
    print(f"-- hot code: {len(hot)} functions with >= 0.05 % of the instructions, {sum(f[1] for f in hot)} bytes; "
          f"the five largest shares:")
    for f, n in functions.most_common(5):
        print(f"  {100 * n / tick_instructions:5.1f} %  {f[1]:6d} B  {f[2][:110]}")
    print(f"-- with the log port's text work the worst step is {max(whole)} instructions")


if __name__ == "__main__":
    main()
