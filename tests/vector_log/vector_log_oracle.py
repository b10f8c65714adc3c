#!/usr/bin/python3
"""Vector ASC and BLF logs: derail_vector_log against Debian python3-can 4.1, and `derail replay`.

1. Our ASC writer (from a golden candump log and a log of every frame kind): python-can's
   ASCReader reads the same frames (id, extended, remote, error, data, channel, direction, time
   to the microsecond).
2. python-can's ASCWriter writes a golden candump log as ASC: our ASC reader yields the frames
   of the candump original (time to the nanosecond as candump has it, interface, kind, id, data).
3. python-can's BLFWriter writes the same frames: our BLF reader yields them likewise.
4. `derail replay X.asc` and `derail replay X.blf` give the output log of `derail replay X.log`
   byte for byte, and its timeline but for the file's name; `--out Y.asc` holds the frames of
   `--out Y.log` (python-can reads it).
5. Memory: `derail replay` of a log 20 times longer, as ASC and as BLF, peaks within 2 MiB of
   the resident memory of the short one (the readers stream: a line, a container).
6. A bad ASC line, a BLF without its magic, a truncated container and corrupt zlib data: our
   tool and `derail replay` fail naming the file and the line or byte offset, exit 2, and
   `derail replay --out` leaves no file.
The measurement's start is marked at the whole second before the first frame (python-can's
writers otherwise keep only its milliseconds in the header, losing the frames' sub-millisecond
part); the writers' own API does it (log_event with that time). Run with /usr/bin/python3.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

import can
from can.io import ASCReader, ASCWriter, BLFReader, BLFWriter, CanutilsLogReader

FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print("FAIL:", what)


def dump(tool, path):
    r = subprocess.run([tool, "dump", path], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{tool} dump {path} failed: {r.stderr}")
    frames = []
    for line in r.stdout.splitlines():
        t, iface, kind, ident, ext, fd, flags, length, direction, data = line.split()
        frames.append(dict(time_ns=int(t), iface=iface, kind=kind, id=int(ident, 16), ext=ext == "1",
                           len=int(length), dir=direction, data=data.rstrip("-")))
    return frames


def without(frames, *keys):
    return [{k: v for k, v in f.items() if k not in keys} for f in frames]


EXTRA_LOG = """(1700000100.250001) can0 110#0011223344556677
(1700000100.250002) can1 7FF#
(1700000100.500000) can0 1ABCDEF0#DEADBEEF T
(1700000101.000000) can0 121#R
(1700000101.000001) can0 1000ABCD#R8
(1700000101.500000) can3 20000004#0004000000000000
(1700000102.999999) can0 000#01
"""


def check_our_asc_read_by_python(tool, work, logs):
    for log in logs:
        asc = os.path.join(work, os.path.basename(log) + ".ours.asc")
        subprocess.run([tool, "to-asc", log, asc], check=True)
        ours = dump(tool, log)
        theirs = list(ASCReader(asc, relative_timestamp=False))
        check(len(theirs) == len(ours), f"python-can reads {len(theirs)} frames of {len(ours)} from {asc}")
        bad = 0
        for f, m in zip(ours, theirs):
            same = (f["kind"] == "error") == m.is_error_frame and m.channel == int(f["iface"][3:])
            same = same and round(m.timestamp * 1e6) == f["time_ns"] // 1000
            if f["kind"] != "error":
                same = same and (m.arbitration_id == f["id"] and m.is_extended_id == f["ext"]
                                 and m.is_remote_frame == (f["kind"] == "remote") and m.is_rx == (f["dir"] != "T"))
                same = same and (m.dlc == f["len"] if f["kind"] == "remote" else bytes(m.data).hex().upper() == f["data"])
            bad += not same
        check(bad == 0, f"{bad} frames of {asc} differ in python-can's reading (id, data, time to the us, channel)")


def python_writes(log, path, writer_class):
    messages = list(CanutilsLogReader(log))
    writer = writer_class(path)
    writer.log_event("Start of measurement", float(math.floor(messages[0].timestamp)))
    for m in messages:
        writer.on_message_received(m)
    writer.stop()


def check_python_written_read_by_us(tool, work, log):
    original = without(dump(tool, log), "dir")
    for ext, writer_class in ((".asc", ASCWriter), (".blf", BLFWriter)):
        path = os.path.join(work, os.path.basename(log).replace(".in.log", ext))
        python_writes(log, path, writer_class)
        ours = without(dump(tool, path), "dir")
        check(ours == original, f"our reader of python-can's {path} yields the frames of {log} "
                                f"({len(ours)} of {len(original)}, first difference at "
                                f"{next((i for i, (a, b) in enumerate(zip(ours, original)) if a != b), '-')})")


def replay(derail, log, out):
    r = subprocess.run([derail, "replay", log, "--out", out], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def check_replays(derail, tool, work, golden, scenario):
    log = os.path.join(work, scenario + ".log")
    shutil.copy(os.path.join(golden, scenario + ".in.log"), log)
    rc, timeline, err = replay(derail, log, os.path.join(work, scenario + ".out.log"))
    check(rc == 0, f"derail replay {log}: {err}")
    with open(os.path.join(work, scenario + ".out.log"), "rb") as f:
        want = f.read()
    for ext, writer_class in ((".asc", ASCWriter), (".blf", BLFWriter)):
        path = os.path.join(work, scenario + ext)
        python_writes(log, path, writer_class)
        out = os.path.join(work, scenario + ext + ".out.log")
        rc, tl, err = replay(derail, path, out)
        check(rc == 0, f"derail replay {path}: {err}")
        with open(out, "rb") as f:
            check(f.read() == want, f"derail replay {path} --out differs from derail replay {log}")
        check(tl.replace(scenario + ext, scenario + ".log", 1) == timeline,
              f"derail replay {path}: the timeline differs from {log}'s")
    out_asc = os.path.join(work, scenario + ".out.asc")
    rc, _, err = replay(derail, log, out_asc)
    check(rc == 0, f"derail replay {log} --out {out_asc}: {err}")
    theirs = [(round(m.timestamp * 1e6), m.arbitration_id, bytes(m.data)) for m in ASCReader(out_asc, relative_timestamp=False)]
    mine = [(round(m.timestamp * 1e6), m.arbitration_id, bytes(m.data)) for m in CanutilsLogReader(os.path.join(work, scenario + ".out.log"))]
    check(theirs == mine, f"python-can reads from {out_asc} the frames of the candump --out ({len(theirs)} of {len(mine)})")


def expect_failure(derail, tool, path, where):
    r = subprocess.run([tool, "dump", path], capture_output=True, text=True)
    check(r.returncode == 2 and path in r.stderr and where in r.stderr,
          f"our reader of {path}: exit {r.returncode}, '{r.stderr.strip()}' (wanted 2, the file and '{where}')")
    out = path + ".out.log"
    rc, _, err = replay(derail, path, out)
    check(rc == 2 and path in err and where in err and not os.path.exists(out),
          f"derail replay {path}: exit {rc}, '{err.strip()}', output {'written' if os.path.exists(out) else 'none'} "
          f"(wanted 2, the file and '{where}', no output)")


def peak_rss_kib(cmd):
    # GNU time (Debian `time`) measures its own child: a child forked from this python would
    # count python's pages in its high-water mark.
    r = subprocess.run(["/usr/bin/time", "-f", "%M", *cmd], capture_output=True, text=True)
    check(r.returncode == 0, f"{' '.join(cmd)}: {r.stderr}")
    return int(r.stderr.strip().splitlines()[-1])


def check_bounded_memory(derail, tool, work, golden):
    short = os.path.join(golden, "straight_cruise_300.in.log")
    lines = open(short).read().splitlines()
    longer = []
    for k in range(20):  # back to back, 20.01 s apart
        for line in lines:
            stamp, rest = line.split(") ", 1)
            us = int(stamp[1:].replace(".", "")) + k * 20_010_000
            longer.append(f"({us // 1000000:010d}.{us % 1000000:06d}) {rest}")
    long_log = os.path.join(work, "long.log")
    open(long_log, "w").write("\n".join(longer) + "\n")
    for name, log in (("short", short), ("long", long_log)):
        subprocess.run([tool, "to-asc", log, os.path.join(work, name + ".asc")], check=True)
        python_writes(log, os.path.join(work, name + ".blf"), BLFWriter)
    for ext in (".asc", ".blf"):
        rss = {name: peak_rss_kib([derail, "replay", os.path.join(work, name + ext), "--quiet", "--out",
                                   os.path.join(work, name + ext + ".out.log")]) for name in ("short", "long")}
        print(f"derail replay {ext}: {len(lines)} frames peak {rss['short']} KiB, {len(longer)} frames {rss['long']} KiB")
        check(rss["long"] - rss["short"] < 2048, f"derail replay of a 20 times longer {ext} log peaks "
                                                 f"{rss['long'] - rss['short']} KiB above the short one's")


def check_bad_files(derail, tool, work, golden):
    log = os.path.join(golden, "straight_cruise_300.in.log")
    asc = os.path.join(work, "good.asc")
    subprocess.run([tool, "to-asc", log, asc], check=True)
    lines = open(asc).read().splitlines(keepends=True)
    bad = os.path.join(work, "bad_line.asc")
    lines[99] = "   1.000000 1  8G0             Rx   d 8 00 11 22 33 44 55 66 77\n"
    open(bad, "w").write("".join(lines))
    expect_failure(derail, tool, bad, "line 100: identifier")
    lines[99] = "   1.000000 1  110             Rx   d 8 00 11 22\n"
    open(bad, "w").write("".join(lines))
    expect_failure(derail, tool, bad, "line 100: fewer data bytes")

    blf = os.path.join(work, "good.blf")
    python_writes(log, blf, BLFWriter)
    data = open(blf, "rb").read()
    check(data[144:148] == b"LOBJ" and int.from_bytes(data[156:160], "little") == 10,
          "python-can's BLF has its first container at byte 144")
    magic = os.path.join(work, "bad_magic.blf")
    open(magic, "wb").write(b"LOGX" + data[4:])
    expect_failure(derail, tool, magic, "byte 0: not a BLF file")
    truncated = os.path.join(work, "truncated.blf")
    open(truncated, "wb").write(data[:144 + 32 + 100])
    expect_failure(derail, tool, truncated, "byte 144: container truncated")
    corrupt = os.path.join(work, "bad_zlib.blf")
    zlib_at = 144 + 32
    check(data[zlib_at] == 0x78 and int.from_bytes(data[zlib_at:zlib_at + 2], "big") % 31 == 0,
          "the container's data starts with a zlib header")
    open(corrupt, "wb").write(data[:zlib_at] + b"\x00\x00" + data[zlib_at + 2:])
    expect_failure(derail, tool, corrupt, "byte 144: container's zlib data is corrupt")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--tool", required=True)
    p.add_argument("--derail", required=True)
    p.add_argument("--golden", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    extra = os.path.join(a.work, "every_kind.log")
    open(extra, "w").write(EXTRA_LOG)
    golden_log = os.path.join(a.golden, "quality_switch_curve_180.in.log")
    check_our_asc_read_by_python(a.tool, a.work, [golden_log, extra])
    for scenario in ("straight_cruise_300.in", "quality_switch_curve_180.in"):
        check_python_written_read_by_us(a.tool, a.work, os.path.join(a.golden, scenario + ".log"))
    for scenario in ("straight_cruise_300", "overspeed_into_curve_300"):
        check_replays(a.derail, a.tool, a.work, a.golden, scenario)
    check_bad_files(a.derail, a.tool, a.work, a.golden)
    check_bounded_memory(a.derail, a.tool, a.work, a.golden)
    print(f"vector_log oracle: {len(FAILURES)} failures (python-can {can.__version__})")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
