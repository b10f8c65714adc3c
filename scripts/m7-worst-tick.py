#!/usr/bin/env python3
"""The Cortex-M7 image's worst tick, searched over a systematic set of inputs.

Generates HIL scenarios (hil/README.md's format) family by family: every RK4 sub-step band
(model/include/derail/model/vehicle.hpp: 8 below 25 km/h, 6 below 40, 4 from 40), curves from
R 6000 m down to R 250 m at balanced to 3 m/s2 unbalanced, flange impacts (curves entered without
a transition), transitions across the speeds, track irregularity, then the library's CRC storm and
bus-off recovery and variants of them with the prediction on in a transition, and a second stage
at the transitions' worst speed. Every run has a lead of 6 s before anything happens, so that the
criteria's windows (the Y/Q processor's 1 024 ticks) are full. The prediction is on with the
built-in map (the monitor's default) unless a scenario says otherwise; the track quality class is
the default (german-low).

Each scenario's input log comes from `derail-hil run --offline --no-golden --keep` (the native
replay's output kept beside it), then scripts/m7-replay.sh runs it on the image under
`qemu-system-arm -icount shift=0` with the per-tick counts, niced; the image's output log must be
byte for byte the native one. Prints the instructions per tick (the monitor's tick and the frames'
decoding, as m7-replay.sh counts them) per run and per family, the maximum and where it occurred
(scenario, tick, time, speed, sub-steps, curve), and the time at 600 MHz for a range of cycles per
instruction.

  scripts/m7-worst-tick.py [--out DIR] [--jobs N] [--family NAME ...] [--list]

Needs build/release (derail, derail-hil) and build/cross-m7 (derail-m7) built; it builds nothing
and runs copies of the three, taken under the build tree's lock (build/.build.lock, or
$DERAIL_BUILD_LOCK) so that a rebuild meanwhile does not change them mid-run. Writes
DIR/summary.txt and DIR/results.json.
"""
import argparse
import bisect
import concurrent.futures
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LEAD_S = 6.0  # the criteria windows (1 024 ticks, 5.12 s) full before the event
G = 9.81
TICK_S = 0.005
CLOCK_HZ = 600e6
# Cycles per instruction: (label, value). See firmware/m7/README.md, "The worst tick, searched".
CPI = [("dual-issue peak", 0.5), ("integer code (CoreMark)", 1.0), ("this mix, optimistic", 1.86),
       ("this mix, pessimistic", 3.51)]


def n(x):  # thousands separated by a space, as the README writes them
    return f"{x:,}".replace(",", " ")


def substeps(v_kmh):
    return 8 if v_kmh < 25.0 else 6 if v_kmh < 40.0 else 4


# --- scenarios ----------------------------------------------------------------------------------------
def seg(length, radius=0.0, cant=0.0, direction="left", entry=0.0, exit_=0.0):
    return {"length_m": float(length), "radius_m": float(radius), "direction": direction, "cant_mm": float(cant),
            "entry_transition_m": float(entry), "exit_transition_m": float(exit_)}


def scenario(name, family, duration, route, speed, extra=""):
    return {"name": name, "family": family, "duration_s": round(duration, 3), "route": route, "speed": speed,
            "extra": extra}


def curve_run(name, family, v_kmh, radius, cant, trans_m, tail_s=4.0, extra="", direction="left"):
    v = v_kmh / 3.6
    lead = max(v * LEAD_S, 1.0)
    route = [seg(lead), seg(20000.0, radius, cant, direction, entry=trans_m)]
    return scenario(name, family, LEAD_S + trans_m / v + tail_s, route, {"constant_kmh": v_kmh}, extra)


def balanced_speed_kmh(radius, cant, a_u):
    return 3.6 * math.sqrt(radius * (a_u + G * cant / 1000.0 / 1.5))


def stage_one():
    runs = []
    for v in [5, 15, 24, 25, 30, 39, 40, 80, 160, 250, 350, 450, 550, 640]:
        runs.append(scenario(f"band_straight_{v}", "sub-step bands, straight", 8.0, [seg(30000.0)],
                             {"constant_kmh": float(v)}))
    for v in [10, 20, 24, 26, 35, 39, 41]:
        runs.append(curve_run(f"band_r250_{v}", "sub-step bands, R 250 m / 150 mm", float(v), 250.0, 150.0,
                              v / 3.6 * 2.0))
    ramp = [seg(5.0), seg(20000.0, 250.0, 150.0, entry=5.0)]
    runs.append(scenario("band_ramp_0_60_r250", "sub-step bands, R 250 m / 150 mm", 16.0, ramp,
                         {"by": "time", "points": [[0, 0.0], [LEAD_S, 0.0], [16, 60.0]]}))
    runs.append(scenario("band_brake_60_0_r250", "sub-step bands, R 250 m / 150 mm", 18.0, ramp,
                         {"by": "time", "points": [[0, 60.0], [LEAD_S, 60.0], [16, 0.0]]}))
    for radius in [250, 400, 600, 1000, 1500, 3000, 6000]:
        for a_u in [0.0, 1.0, 2.0, 3.0]:
            v = min(640.0, round(balanced_speed_kmh(radius, 150.0, a_u), 1))
            runs.append(curve_run(f"curve_r{radius}_au{a_u:g}", "curves R 250-6000 m / 150 mm, a_u 0-3 m/s2", v,
                                  float(radius), 150.0, v / 3.6 * 2.0))
    impacts = [(250, 0, 20), (250, 0, 60), (250, 0, 100), (600, 0, 150), (1500, 150, 250), (1500, 150, 300)]
    for radius, cant, v in impacts:
        runs.append(curve_run(f"impact_r{radius}_c{cant}_{v}", "flange impact (no transition)", float(v),
                              float(radius), float(cant), 0.0, tail_s=6.0))
    lead = 60 / 3.6 * LEAD_S
    s_curve = [seg(lead), seg(40.0, 250.0, 0.0, "left"), seg(20000.0, 250.0, 0.0, "right")]
    runs.append(scenario("impact_s_curve_r250_60", "flange impact (no transition)", LEAD_S + 10.0, s_curve,
                         {"constant_kmh": 60.0}))
    for radius, speeds in [(1500, [20, 30, 60, 120, 200, 250, 278, 300]), (600, [120, 160]),
                           (250, [20, 30, 60, 90])]:
        for v in speeds:
            runs.append(curve_run(f"transition_r{radius}_{v}", "transitions (6 s long)", float(v), float(radius),
                                  150.0, v / 3.6 * 6.0, tail_s=3.0))
    for spectrum in ["german-low", "german-high"]:
        irr = f'[irregularity]\nspectrum = "{spectrum}"\nseed = 3\n'
        runs.append(scenario(f"irregular_{spectrum}_straight_300", "track irregularity", 10.0, [seg(30000.0)],
                             {"constant_kmh": 300.0}, irr))
        runs.append(curve_run(f"irregular_{spectrum}_r1500_250", "track irregularity", 250.0, 1500.0, 150.0,
                              250 / 3.6 * 2.0, extra=irr))
        runs.append(curve_run(f"irregular_{spectrum}_r250_30", "track irregularity", 30.0, 250.0, 150.0,
                              30 / 3.6 * 2.0, extra=irr))
    storm = '[[fault]]\nkind = "crc"\nmessage = ["VehicleMotion", "TrackGeometry"]\nstart_s = {a}\nend_s = {b}\nrate_hz = 10000.0\n'
    bus_off = ('[[fault]]\nkind = "bus_off"\nstart_s = {a}\n[[fault]]\nkind = "drop"\n'
               'message = ["VehicleMotion", "TrackGeometry", "TrackPreview"]\nstart_s = {a}\nend_s = {b}\n'
               '[[fault]]\nkind = "restart"\nstart_s = {b}\n')
    family = "CRC storm and bus-off (prediction on)"
    runs.append(curve_run("storm_transition_r1500_278", family, 278.0, 1500.0, 150.0, 278 / 3.6 * 6.0, tail_s=3.0,
                          extra=storm.format(a=LEAD_S, b=LEAD_S + 3.0)))
    runs.append(curve_run("storm_r250_20", family, 20.0, 250.0, 150.0, 20 / 3.6 * 2.0,
                          extra=storm.format(a=LEAD_S, b=LEAD_S + 3.0)))
    runs.append(curve_run("bus_off_transition_r1500_278", family, 278.0, 1500.0, 150.0, 278 / 3.6 * 6.0,
                          tail_s=3.0, extra=bus_off.format(a=LEAD_S + 2.0, b=LEAD_S + 3.0)))
    runs.append(curve_run("bus_off_r250_20", family, 20.0, 250.0, 150.0, 20 / 3.6 * 2.0,
                          extra=bus_off.format(a=LEAD_S + 1.0, b=LEAD_S + 2.0)))
    for lib in ["crc_storm", "bus_off_recovery"]:
        runs.append({"name": lib, "family": "HIL library: CRC storm, bus-off (prediction off)",
                     "library": os.path.join(ROOT, "hil", "scenarios", lib + ".toml")})
    return runs


def stage_two(v_kmh, worst):
    # The worst run of stage one again, 10 s longer: the criteria windows full of its state.
    runs = [] if worst is None else [dict(worst, name=worst["name"] + "_long", family="the worst run, 10 s longer",
                                          duration_s=worst["duration_s"] + 10.0)]
    family = f"at the transitions' worst speed ({v_kmh:g} km/h)"
    v = v_kmh / 3.6
    for radius in [400, 1000, 3000]:
        runs.append(curve_run(f"worst_transition_r{radius}", family, v_kmh, float(radius), 150.0, v * 6.0, 3.0))
    lead = v * LEAD_S
    reverse = [seg(lead), seg(v * 8.0, 1500.0, 150.0, "left", entry=v * 4.0, exit_=v * 2.0),
               seg(20000.0, 1500.0, 150.0, "right", entry=v * 2.0)]
    runs.append(scenario("worst_reverse_r1500", family, LEAD_S + 14.0, reverse, {"constant_kmh": v_kmh}))
    runs.append(curve_run("worst_transition_r1500_german_high", family, v_kmh, 1500.0, 150.0, v * 6.0, 3.0,
                          extra='[irregularity]\nspectrum = "german-high"\nseed = 5\n'))
    runs.append(curve_run("worst_transition_r1500_prediction_off", family, v_kmh, 1500.0, 150.0, v * 6.0, 3.0,
                          extra="[monitor.prediction]\nenabled = false\n"))
    return runs


def to_toml(s):
    lines = [f'name = "{s["name"]}"', f'description = "m7-worst-tick: {s["family"]}"',
             f'duration_s = {s["duration_s"]}', ""]
    for r in s["route"]:
        lines.append("[[route]]")
        lines += [f'{k} = "{v}"' if isinstance(v, str) else f"{k} = {v}" for k, v in r.items()]
        lines.append("")
    lines.append("[speed]")
    for k, v in s["speed"].items():
        lines.append(f'{k} = "{v}"' if isinstance(v, str) else f"{k} = {json.dumps(v)}")
    return "\n".join(lines) + "\n\n" + s["extra"]


# --- where a tick is: speed and curvature from the scenario's own definition ---------------------------
class Where:
    def __init__(self, spec):
        sp = spec["speed"]
        self.points = [(0.0, sp["constant_kmh"])] if "constant_kmh" in sp else [(float(t), float(v)) for t, v in sp["points"]]
        self.bounds, self.curv, self.cant, self.ramps = [], [], [], []
        pos = 0.0
        route = spec["route"]
        for r in route:
            k = 0.0 if r.get("radius_m", 0.0) == 0.0 else (1 if r.get("direction", "left") == "left" else -1) / r["radius_m"]
            self.curv.append(k)
            self.cant.append(r.get("cant_mm", 0.0))
            pos += r["length_m"]
            self.bounds.append(pos)
        for j in range(len(route) - 1):
            self.ramps.append((self.bounds[j] - route[j].get("exit_transition_m", 0.0),
                               self.bounds[j] + route[j + 1].get("entry_transition_m", 0.0), j))
        # distance on a 1 ms grid, as the generator integrates it
        self.dist = [0.0]
        for i in range(int(spec.get("duration_s", 3600) * 1000) + 2000):
            self.dist.append(self.dist[-1] + self.speed(i / 1000.0) / 3.6 / 1000.0)

    def speed(self, t):
        pts = self.points
        if t <= pts[0][0]:
            return pts[0][1]
        for (t0, v0), (t1, v1) in zip(pts, pts[1:]):
            if t <= t1:
                return v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        return pts[-1][1]

    def at(self, t):
        s = self.dist[min(len(self.dist) - 1, int(t * 1000))]
        for a, b, j in self.ramps:
            if a <= s <= b and b > a:
                f = (s - a) / (b - a)
                k = self.curv[j] + f * (self.curv[j + 1] - self.curv[j])
                cant = self.cant[j] + f * (self.cant[j + 1] - self.cant[j])
                return s, k, cant, f"transition {100 * f:.0f} %"
        j = min(bisect.bisect_left(self.bounds, s), len(self.bounds) - 1)
        return s, self.curv[j], self.cant[j], "straight" if self.curv[j] == 0 else "curve"


def describe(spec, tick):
    w = Where(spec)
    t = tick * TICK_S
    v = w.speed(t)
    s, k, cant, part = w.at(t)
    radius = f"R {1 / abs(k):.0f} m" if abs(k) > 1e-9 else "straight"
    return {"t_s": round(t, 3), "speed_kmh": round(v, 1), "substeps": substeps(v), "distance_m": round(s, 1),
            "geometry": f"{radius}, cant {cant:.0f} mm ({part})"}


# --- runs ---------------------------------------------------------------------------------------------
def run_m7(spec, work):
    name = spec["name"]
    keep = os.path.join(work, "keep")
    args = [os.path.join(ROOT, "scripts", "m7-replay.sh"), os.path.join(keep, name + ".in.log"),
            os.path.join(work, "m7", name + ".out.log"), "--name", name, "--ticks", os.path.join(work, "m7", name + ".ticks")]
    config = os.path.join(keep, name + ".monitor.toml")
    if os.path.exists(config):
        args += ["--config", config]
    env = dict(os.environ, DERAIL_M7_NO_BUILD="1", DERAIL_M7_NATIVE_BUILD=os.path.join(work, "native"),
               DERAIL_M7_BUILD=os.path.join(work, "cross-m7"))
    begin = time.time()
    p = subprocess.run(["nice", "-n", "10"] + args, capture_output=True, text=True, env=env)
    wall = time.time() - begin
    if p.returncode != 0:
        return {"name": name, "error": (p.stderr or p.stdout).strip()[-400:]}
    with open(os.path.join(work, "m7", name + ".ticks"), "rb") as f:
        data = f.read()
    recs = [struct.unpack_from("<4I", data, 16 * i) for i in range(len(data) // 16)]
    monitor = [40 * (st - po + re - se) for st, po, re, se in recs]
    worst = max(range(len(monitor)), key=lambda i: monitor[i])
    ordered = sorted(monitor)
    same = open(os.path.join(work, "m7", name + ".out.log"), "rb").read() == open(
        os.path.join(keep, name + ".out.log"), "rb").read()
    return {"name": name, "ticks": len(monitor), "p50": ordered[len(ordered) // 2],
            "p99": ordered[max(0, math.ceil(0.99 * len(ordered)) - 1)], "max": monitor[worst], "tick": worst,
            "with_port_max": max(40 * r[0] for r in recs), "same_as_native": same, "wall_s": round(wall, 1)}


def run_family(specs, work, jobs):
    scen_dir = os.path.join(work, "scenarios")
    paths = []
    for s in specs:
        if "library" in s:
            with open(s["library"], "rb") as f:
                s.update({k: v for k, v in tomllib.load(f).items() if k in ("duration_s", "route", "speed")})
            paths.append(s["library"])
        else:
            path = os.path.join(scen_dir, s["name"] + ".toml")
            with open(path, "w") as f:
                f.write(to_toml(s))
            paths.append(path)
    native = os.path.join(work, "native", "bin")
    p = subprocess.run(["nice", "-n", "10", os.path.join(native, "derail-hil"), "run", "--offline", "--no-golden",
                        "--derail", os.path.join(native, "derail"), "--keep", os.path.join(work, "keep")] + paths,
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("m7-worst-tick: derail-hil run --offline failed:\n" + p.stdout[-2000:] + p.stderr[-2000:])
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for s, r in zip(specs, pool.map(lambda s: run_m7(s, work), specs)):
            r["family"] = s["family"]
            if "error" not in r:
                r.update(describe(s, r["tick"]))
            results.append(r)
            line = (f"  {r['name']:<40} ERROR {r['error']}" if "error" in r else
                    f"  {r['name']:<40} {r['ticks']:>5} ticks  p50 {n(r['p50']):>9}  max {n(r['max']):>9}  at tick {r['tick']}"
                    f" ({r['t_s']} s, {r['speed_kmh']} km/h, {r['substeps']} sub-steps, {r['geometry']})"
                    f"{'' if r['same_as_native'] else '  OUTPUT DIFFERS FROM derail replay'}  [{r['wall_s']} s]")
            print(line, flush=True)
    return results


def report(results, elapsed):
    ok = [r for r in results if "error" not in r]
    out = ["| family | runs | ticks | p50 (median run) | max | where (scenario, tick, time, speed, sub-steps, geometry) |",
           "|---|---:|---:|---:|---:|---|"]
    families = []
    for r in results:
        if r["family"] not in families:
            families.append(r["family"])
    for fam in families:
        rs = [r for r in ok if r["family"] == fam]
        if not rs:
            continue
        w = max(rs, key=lambda r: r["max"])
        med = sorted(r["p50"] for r in rs)[len(rs) // 2]
        out.append(f"| {fam} | {len(rs)} | {n(sum(r['ticks'] for r in rs))} | {n(med)} | {n(w['max'])} | {w['name']}, tick "
                   f"{w['tick']} ({w['t_s']} s), {w['speed_kmh']} km/h, {w['substeps']} sub-steps, {w['geometry']} |")
    w = max(ok, key=lambda r: r["max"])
    out.append("")
    out.append(f"searched maximum: {n(w['max'])} instructions, {w['name']} tick {w['tick']} ({w['t_s']} s), "
               f"{w['speed_kmh']} km/h, {w['substeps']} sub-steps, {w['geometry']}; with the log port's text work "
               f"{n(max(r['with_port_max'] for r in ok))}")
    for label, cpi in CPI:
        ms = w["max"] * cpi / CLOCK_HZ * 1e3
        out.append(f"  at {cpi:.2f} cycles per instruction ({label}): {ms:.2f} ms at 600 MHz, {100 * ms / 5.0:.0f} % of the 5 ms period")
    bad = [r["name"] for r in results if "error" in r or not r.get("same_as_native", False)]
    out.append(f"{len(ok)} runs, {n(sum(r['ticks'] for r in ok))} ticks, {elapsed:.0f} s; "
               + (f"FAILED or differing from derail replay: {', '.join(bad)}" if bad else "every output log identical to derail replay's"))
    return "\n".join(out)


def snapshot(work):
    """Copies of the binaries, taken under the shared build's lock: others rebuild build/release meanwhile."""
    native, m7 = os.path.join(ROOT, "build", "release", "bin"), os.path.join(ROOT, "build", "cross-m7", "firmware", "m7")
    for d in ["native/bin", "cross-m7/firmware/m7"]:
        os.makedirs(os.path.join(work, d), exist_ok=True)
    copy = (f"cp {native}/derail {native}/derail-hil {work}/native/bin/ && "
            f"cp {m7}/derail-m7.elf {work}/cross-m7/firmware/m7/")
    lock = os.environ.get("DERAIL_BUILD_LOCK", os.path.join(ROOT, "build", ".build.lock"))
    subprocess.run(["flock", lock, "sh", "-c", copy], check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "m7-worst-tick"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--family", action="append", help="only the families whose name starts with this")
    ap.add_argument("--list", action="store_true", help="list the scenarios and exit")
    a = ap.parse_args()
    specs = stage_one()
    if a.family:
        specs = [s for s in specs if any(s["family"].startswith(f) for f in a.family)]
    if a.list:
        for s in specs:
            print(f"{s['family']:<50} {s['name']}")
        return
    for d in ["scenarios", "keep", "m7"]:
        shutil.rmtree(os.path.join(a.out, d), ignore_errors=True)
        os.makedirs(os.path.join(a.out, d))
    snapshot(a.out)
    begin = time.time()
    results = run_family(specs, a.out, a.jobs)
    trans = [r for r in results if r["family"].startswith("transitions") and "error" not in r]
    if trans:
        worst = max(trans, key=lambda r: r["max"])
        print(f"stage two at the transitions' worst speed, {worst['speed_kmh']:g} km/h ({worst['name']})", flush=True)
        top = max((r for r in results if "error" not in r), key=lambda r: r["max"])
        spec = next((s for s in specs if s["name"] == top["name"] and "library" not in s), None)
        results += run_family(stage_two(worst["speed_kmh"], spec), a.out, a.jobs)
    text = report(results, time.time() - begin)
    print(text)
    with open(os.path.join(a.out, "summary.txt"), "w") as f:
        f.write(text + "\n")
    with open(os.path.join(a.out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    if any("error" in r or not r.get("same_as_native", False) for r in results):
        sys.exit(1)


if __name__ == "__main__":
    main()
