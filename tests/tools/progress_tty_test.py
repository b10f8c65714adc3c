#!/usr/bin/env python3
"""Progress on standard error only on a terminal (tools/progress.hpp), end to end: each long
command run with stderr to a file prints no progress; on a pseudo-terminal (python3 pty) it shows
done/total, elapsed and the time left, and nothing with --quiet; standard output is the same
either way.
  progress_tty_test.py DERAIL DERAIL_HIL SCENARIO.toml WORKDIR
"""
import os
import pty
import select
import subprocess
import sys

derail, derail_hil, scenario, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
failures = []

SWEEP = [derail, "sweep", "--from", "200", "--to", "300", "--step", "10", "--creep", "linear",
         "--settle-s", "5.1", "--window-s", "0.1", "--radius-m", "0", "--threads", "2"]
COMMANDS = [
    ("derail sweep", SWEEP, "11/11 (100 %)"),
    ("derail critical-speed", [derail, "critical-speed", "--resolution", "50", "--threads", "2"], "18/18 (100 %)"),
    ("derail map build", [derail, "map", "build", "--grid", "reduced", "--quality", "ideal", "--threads", "2",
                          "--out", os.path.join(work, "m.map")], "37/37 (100 %)"),  # 36 curve cells and straight track once
    ("derail-hil run", [derail_hil, "run", "--offline", scenario, "--derail", derail, "--no-golden"],
     "1/1 (100 %)"),
]


def run_on_file(cmd):
    with open(os.path.join(work, "stderr.txt"), "w+b") as err:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=err)
        err.seek(0)
        return p.returncode, p.stdout, err.read()


def run_on_pty(cmd):
    """stderr on a pseudo-terminal, stdout a pipe; everything the terminal got."""
    master, slave = pty.openpty()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    got, out = b"", b""
    out_fd = p.stdout.fileno()
    fds = [master, out_fd]
    while fds:
        ready, _, _ = select.select(fds, [], [], 60)
        if not ready:
            break
        for fd in ready:
            try:
                chunk = os.read(fd, 65536)
            except OSError:  # the terminal's other side closed
                chunk = b""
            if not chunk:
                fds.remove(fd)
            elif fd == master:
                got += chunk
            else:
                out += chunk
    p.wait()
    os.close(master)
    return p.returncode, out, got


for label, cmd, final in COMMANDS:
    marker = (label + ":").encode()
    rc, out_file, err_file = run_on_file(cmd)
    if rc != 0:
        failures.append(f"{label}: exit status {rc} with stderr to a file: {err_file!r}")
        continue
    if marker in err_file or b"\r" in err_file or b"elapsed" in err_file:
        failures.append(f"{label}: progress with stderr not a terminal: {err_file!r}")
    rc, out_tty, tty = run_on_pty(cmd)
    text = tty.decode(errors="replace")
    if rc != 0 or f"{label}: {final}" not in text or "elapsed" not in text:
        failures.append(f"{label}: no progress '{label}: {final} ... elapsed' on a terminal (rc {rc}): {text!r}")
    if label != "derail-hil run" and "left" not in text and "estimating" not in text:
        failures.append(f"{label}: no estimate of the time left on a terminal: {text!r}")
    if label == "derail sweep" and out_tty != out_file:  # the others' stdout carries times
        failures.append(f"{label}: standard output differs with stderr on a terminal")
    rc, _, tty_quiet = run_on_pty(cmd + ["--quiet"])
    if rc != 0 or marker + b" 0/" in tty_quiet or b"elapsed" in tty_quiet:
        failures.append(f"{label} --quiet: progress on a terminal (rc {rc}): {tty_quiet!r}")
    print(f"{label}: off a terminal none, on a terminal {len(tty)} bytes ending {text.strip()[-70:]!r}, "
          f"--quiet none")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("OK")
