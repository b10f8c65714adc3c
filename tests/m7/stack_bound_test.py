#!/usr/bin/env python3
"""scripts/m7_stack_bound.py on the synthetic call graphs of tests/m7/stack_bound (GCC's .ci and
.su formats): a known chain gives its known sum, and what the analysis must refuse is refused
(recursion, an indirect call without listed targets, dynamic stack without a bound, an unknown
callee, a library function without a figure, a bound over the stack).
usage: stack_bound_test.py [REPO_ROOT]"""
import copy
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(ROOT, "scripts", "m7_stack_bound.py")
FIXTURES = os.path.join(ROOT, "tests", "m7", "stack_bound")
CHAIN = [os.path.join(FIXTURES, f) for f in ("chain_main.cpp.ci", "chain_other.cpp.ci")]
with open(os.path.join(FIXTURES, "tables.json"), encoding="utf-8") as f:
    TABLES = json.load(f)
failures = []


def run(name, ci, thread, tables=TABLES, extra=()):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(tables, f)
    try:
        # The fixtures name their files relative to the fixtures' folder, as GCC does the sources.
        p = subprocess.run([sys.executable, SCRIPT, "--tables", f.name, "--ci", *ci, "--thread", thread,
                            "--source-root", FIXTURES, *extra], capture_output=True, text=True)
    finally:
        os.unlink(f.name)
    return p.returncode, p.stdout, p.stderr


def expect(name, got, status, *texts):
    code, out, err = got
    if code != status:
        failures.append(f"{name}: exit {code}, expected {status}\n{out}{err}")
    for text in texts:
        if text not in out + err:
            failures.append(f"{name}: no '{text}' in\n{out}{err}")


# main -> a -> (indirect, listed) d: 16 + 32 + 120 = 168 (the other paths are shallower: main -> a ->
# b -> memset 108, main -> c -> helper 64); isr -> b -> memset: 24 + 48 + 12 = 84, + the 108 B frame.
expect("chain", run("chain", CHAIN, "main", extra=["--handler", "isr=0", "--stack", "4096"]), 0,
       "main                                     168 B", "isr                                       84 B",
       "bound: 168 B thread (Reset) + 192 B priority 0 (isr): 84 + 108 B frame = 360 B",
       "      16 B  main  chain_main.cpp:3:5\n      32 B  a  chain_main.cpp:8:6\n     120 B  d  chain_other.cpp:6:6\n",
       "  a (chain_main.cpp:10:9)\n    -> d 120 B", "bound 360 B of the 4096 B stack")
# Two handlers of different priorities nest: each level adds its deepest handler and a frame.
expect("levels", run("levels", CHAIN, "main", extra=["--handler", "isr=1", "--handler", "_Z1bv=0"]), 0,
       "bound: 168 B thread (Reset) + 192 B priority 1 (isr): 84 + 108 B frame + 168 B priority 0 (_Z1bv): 60 + 108 B "
       "frame = 528 B")
expect("over the stack", run("over", CHAIN, "main", extra=["--handler", "isr=0", "--stack", "359"]), 1,
       "the bound 360 B exceeds the 359 B stack")
expect("recursion", run("recursion", [os.path.join(FIXTURES, "recursion.cpp.ci")], "main"), 1,
       "recursion: bool even(unsigned int) (_Z4evenj) -> bool odd(unsigned int) (_Z3oddj) -> "
       "bool even(unsigned int) (_Z4evenj)")
unlisted = copy.deepcopy(TABLES)
del unlisted["indirect"]["_Z1av"]
expect("unlisted indirect call", run("unlisted", CHAIN, "main", unlisted), 1,
       "indirect call at chain_main.cpp:10:9 in void a() (_Z1av): no targets listed in the table")
absent = copy.deepcopy(TABLES)
absent["indirect"]["_Z1av"]["targets"] = ["_Z7missingv"]
expect("indirect target not in the image", run("absent", CHAIN, "main", absent), 1,
       "_Z7missingv, a listed target of void a()'s indirect calls, is not in the image")
# A target an image may leave out is counted where it is linked, skipped where not.
optional = copy.deepcopy(TABLES)
optional["indirect"]["_Z1av"] = {"targets": [], "targets_if_linked": ["_Z7missingv"], "why": "not linked"}
expect("optional target not linked", run("optional absent", CHAIN, "main", optional), 0,
       "main                                     108 B")
optional["indirect"]["_Z1av"]["targets_if_linked"] = ["_Z7missingv", "_Z1dv"]
expect("optional target linked", run("optional present", CHAIN, "main", optional), 0,
       "main                                     168 B")
expect("dynamic stack", run("dynamic", CHAIN, "_Z3dynv"), 1, "int dyn() (_Z3dynv) has dynamic stack and no bound")
bounded = copy.deepcopy(TABLES)
bounded["dynamic"] = {"_Z3dynv": {"bytes": 64, "why": "the test's bound"}}
expect("dynamic stack, listed", run("bounded", CHAIN, "_Z3dynv", bounded), 0, "bound 64 B")
expect("unknown callee", run("unknown", CHAIN, "_Z7unknownv"), 1,
       "void external() (_Z8externalv), called from void unknown(): not compiled with -fstack-usage")
no_memset = copy.deepcopy(TABLES)
del no_memset["library"]["memset"]
expect("library function without a figure", run("no memset", CHAIN, "main", no_memset), 1,
       "(memset), called from void b(): not compiled with -fstack-usage and not in the table")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("m7 stack bound: 12 cases pass")
