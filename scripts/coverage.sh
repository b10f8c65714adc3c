#!/usr/bin/env bash
# Line and branch coverage of the product code (model/, firmware/, io/, and firmware/monitor, the
# core, on its own) from the tests of the coverage preset (clang 14 --coverage, the product only,
# as the sanitizer preset builds it), the live vcan tests included. Prints one line per part,
# writes the HTML report to build/coverage/coverage/index.html and fails when a part falls below
# its floor in scripts/coverage-floors.txt (the measured figures rounded down: coverage may rise,
# never fall; raise a floor in the commit that raises the figure).
#   scripts/coverage.sh           configure, build, test, report, check
#   scripts/coverage.sh --built   the build is done (scripts/test.sh builds it in the background)
# Needs gcovr and llvm-cov-14 (scripts/install-deps.sh all).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/coverage
floors=scripts/coverage-floors.txt
if [[ "${1:-}" != --built ]]; then
  cmake --preset coverage >/dev/null
  nice -n 10 cmake --build --preset coverage -j "$(nproc)"
fi
# Counters from the tests alone: the build runs a generator, and an earlier run leaves its own.
find "$build" -name '*.gcda' -delete
# As scripts/test.sh: the live tests last, alone on the cores, a failed one run once more. Their
# timing bounds are the release build's to hold (scripts/test.sh): the instrumented monitor ticks
# slower, so here a live failure is reported and its counts are kept.
ctest --preset coverage --repeat until-pass:2 -LE 'long|vcan'
ctest --preset coverage --repeat until-pass:2 -L vcan ||
  echo "coverage.sh: a live test failed in the coverage build (its counts are kept)" >&2

report=$build/coverage
rm -rf "$report"
mkdir -p "$report"
# Product sources only (their headers included); the tests, tools and generated sources are not.
gcovr --root . --object-directory "$build" --gcov-executable 'llvm-cov-14 gcov' -j "$(nproc)" \
  --filter '(model|firmware|io)/' --exclude '.*/tests?/' --exclude-unreachable-branches \
  --html-details "$report/index.html" --html-title 'derail: coverage of the product code' \
  --json-summary "$report/summary.json" --print-summary >"$report/gcovr.log"

python3 - "$report/summary.json" "$floors" <<'EOF'
import json, sys

summary, floors_file = sys.argv[1], sys.argv[2]
# part -> path prefix; firmware/monitor is counted in firmware too.
parts = {"model": "model/", "firmware": "firmware/", "firmware/monitor": "firmware/monitor/", "io": "io/"}
totals = {p: [0, 0, 0, 0] for p in parts}
for f in json.load(open(summary))["files"]:
    for part, prefix in parts.items():
        if f["filename"].startswith(prefix):
            t = totals[part]
            t[0] += f["line_covered"]; t[1] += f["line_total"]
            t[2] += f["branch_covered"]; t[3] += f["branch_total"]
pct = lambda covered, total: 100.0 * covered / total if total else 100.0
measured = {}
for part, (lc, lt, bc, bt) in totals.items():
    measured[part] = (pct(lc, lt), pct(bc, bt))
    print(f"coverage {part:17s} lines {measured[part][0]:5.1f} % ({lc}/{lt})  "
          f"branches {measured[part][1]:5.1f} % ({bc}/{bt})")
failed = False
for row in open(floors_file):
    row = row.split("#")[0].split()
    if not row:
        continue
    part, floor_lines, floor_branches = row[0], float(row[1]), float(row[2])
    if part not in measured:
        print(f"coverage.sh: {floors_file} names an unknown part {part}", file=sys.stderr)
        failed = True
        continue
    for kind, value, floor in (("lines", measured[part][0], floor_lines),
                               ("branches", measured[part][1], floor_branches)):
        if value < floor:
            print(f"coverage.sh: {part}: {kind} {value:.2f} % is below its floor {floor:.1f} % "
                  f"({floors_file})", file=sys.stderr)
            failed = True
sys.exit(1 if failed else 0)
EOF
echo "coverage.sh: report $report/index.html"
