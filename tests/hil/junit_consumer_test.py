#!/usr/bin/env python3
"""derail-hil --junit read as a CI server reads it (Jenkins, GitLab): runs a derail-hil command
that writes FILE.xml, then checks with xml.etree the structure they accept (root <testsuites>;
each <testsuite> with name, tests, failures, errors, time, its counts equal to its cases; each
<testcase> with name, classname = the suite, time; each <failure> with a message), that the
expected cases fail and no others, and, with xmllint (libxml2-utils), that it is valid against
tests/hil/junit.xsd.
  junit_consumer_test.py --xml FILE.xml [--fail NAME]... [--rc N] -- derail-hil run ... --junit FILE.xml
"""
import argparse
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def number(el, attr, kind):
    v = el.get(attr)
    if v is None:
        fail(f"<{el.tag} name={el.get('name')!r}> has no {attr}")
    try:
        x = kind(v)
    except ValueError:
        fail(f"<{el.tag}> {attr}={v!r} is not a number")
    if x < 0:
        fail(f"<{el.tag}> {attr}={v!r} is negative")
    return x


def check_suite(suite):
    name = suite.get("name")
    if not name:
        fail("a <testsuite> without a name")
    number(suite, "time", float)
    cases = suite.findall("testcase")
    if len(suite) != len(cases):
        fail(f"suite {name}: children other than <testcase>")
    counts = {"tests": len(cases)}
    failed = []
    for outcome in ("failure", "error", "skipped"):
        with_it = [c for c in cases if c.find(outcome) is not None]
        counts[{"failure": "failures", "error": "errors", "skipped": "skipped"}[outcome]] = len(with_it)
        if outcome == "failure":
            failed = [c.get("name") for c in with_it]
    for attr, n in counts.items():
        if attr == "skipped" and suite.get(attr) is None:
            continue
        if number(suite, attr, int) != n:
            fail(f"suite {name}: {attr}={suite.get(attr)} but {n} such cases")
    for c in cases:
        if not c.get("name"):
            fail(f"suite {name}: a <testcase> without a name")
        if c.get("classname") != name:
            fail(f"suite {name}: case {c.get('name')!r} has classname {c.get('classname')!r}")
        number(c, "time", float)
        f = c.find("failure")
        if f is not None and not f.get("message"):
            fail(f"suite {name}: the failure of {c.get('name')!r} has no message")
    return counts, failed


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--xml", required=True)
    ap.add_argument("--fail", action="append", default=[], help="a case that must fail (its name)")
    ap.add_argument("--rc", type=int, default=None, help="the command's expected exit status")
    ap.add_argument("command", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.command[1:] if a.command[:1] == ["--"] else a.command
    os.makedirs(os.path.dirname(os.path.abspath(a.xml)), exist_ok=True)
    if os.path.exists(a.xml):
        os.remove(a.xml)
    p = subprocess.run(cmd, capture_output=True, text=True)
    print(p.stdout + p.stderr)
    if a.rc is not None and p.returncode != a.rc:
        fail(f"exit status {p.returncode}, expected {a.rc}")
    root = ET.parse(a.xml).getroot()
    if root.tag != "testsuites":
        fail(f"root element <{root.tag}>, expected <testsuites>")
    total = {"tests": 0, "failures": 0, "errors": 0}
    failed = []
    for suite in root:
        if suite.tag != "testsuite":
            fail(f"<{suite.tag}> under <testsuites>")
        counts, f = check_suite(suite)
        failed += f
        for k in total:
            total[k] += counts[k]
    for k, n in total.items():
        if number(root, k, int) != n:
            fail(f"<testsuites> {k}={root.get(k)} but {n} in its suites")
    if sorted(failed) != sorted(a.fail):
        fail(f"failed cases {failed}, expected {a.fail}")
    for c in root.iter("failure"):
        if "expected" not in c.get("message") or "seen" not in c.get("message"):
            fail(f"failure message {c.get('message')!r} does not say what was expected and seen")
    xmllint = shutil.which("xmllint")
    if xmllint is None:
        fail("xmllint not found (Debian libxml2-utils, scripts/install-deps.sh)")
    v = subprocess.run([xmllint, "--noout", "--schema", os.path.join(HERE, "junit.xsd"), a.xml],
                       capture_output=True, text=True)
    if v.returncode != 0:
        fail(f"xmllint --schema junit.xsd: {v.stderr}")
    print(f"OK: {total['tests']} cases in {len(root)} suites, failures {failed}; valid against junit.xsd")


if __name__ == "__main__":
    main()
