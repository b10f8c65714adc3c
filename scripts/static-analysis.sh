#!/usr/bin/env bash
# Static analysis of the product code: clang-tidy-14 (the checks of .clang-tidy) and cppcheck
# (warning, performance, portability) over the translation units of model/, firmware/ and io/ in
# the release build's compile_commands.json (not tests, tools, cli, hil). Prints each finding as
# FILE:LINE: ... [check], a count per check, and exits 1 on any finding. Why the checks are what
# they are: docs/static-analysis.md.
#   scripts/static-analysis.sh [BUILD_DIR]   BUILD_DIR: a configured build (default build/release)
# DERAIL_STATIC_JOBS: clang-tidy instances at once (default 2); they run at nice 10.
# DERAIL_STATIC_ONLY: a regular expression; only the product sources whose path matches it.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${1:-build/release}
jobs=${DERAIL_STATIC_JOBS:-2}
out=build/static-analysis
if [[ ! -f "$build/compile_commands.json" ]]; then
  echo "static-analysis.sh: no $build/compile_commands.json (configure the build first)" >&2
  exit 2
fi
mkdir -p "$out"
# The product's translation units, each once (a source built into two targets is analysed once).
python3 - "$build/compile_commands.json" "$out/compile_commands.json" "$root" "${DERAIL_STATIC_ONLY:-}" <<'EOF'
import json, re, sys
entries, seen, keep = json.load(open(sys.argv[1])), set(), []
product = re.compile(re.escape(sys.argv[3]) + r'/(model|firmware|io)/')
only = re.compile(sys.argv[4])
for e in entries:
    if product.match(e['file']) and only.search(e['file']) and e['file'] not in seen:
        seen.add(e['file'])
        keep.append(e)
json.dump(keep, open(sys.argv[2], 'w'), indent=1)
print(f"static-analysis.sh: {len(keep)} translation units", file=sys.stderr)
EOF

status=0
# clang-tidy: a finding is a "FILE:LINE:COL: warning|error: ... [check]" line; the same one from a
# header seen by several translation units counts once.
nice -n 10 run-clang-tidy-14 -quiet -j "$jobs" -p "$out" \
  -header-filter="^$root/(model|firmware|io)/.*(include|src)/" >"$out/clang-tidy.log" 2>&1 || true
sed 's/\x1b\[[0-9;]*m//g' "$out/clang-tidy.log" |
  grep -E '^/[^ ]+:[0-9]+:[0-9]+: (warning|error): .*\[[^]]+\]$' | sed "s|^$root/||" | sort -u >"$out/clang-tidy.findings" || true
if [[ -s "$out/clang-tidy.findings" ]]; then
  cat "$out/clang-tidy.findings"
  echo "static-analysis.sh: clang-tidy findings per check:"
  grep -oE '\[[^]]+\]$' "$out/clang-tidy.findings" | sort | uniq -c | sort -rn
  status=1
fi

# cppcheck: system headers are not given to it (missingIncludeSystem); --inline-suppr reads
# `// cppcheck-suppress ID ; reason` on the line before a finding.
nice -n 10 cppcheck --project="$out/compile_commands.json" --std=c++20 -q \
  --enable=warning,performance,portability --inline-suppr --suppress=missingIncludeSystem \
  --template='{file}:{line}: {severity}: {message} [{id}]' >"$out/cppcheck.log" 2>&1 || true
grep -E '^[^ ]+:[0-9]+: [a-z]+: .*\[[^]]+\]$' "$out/cppcheck.log" | sed "s|^$root/||" | sort -u >"$out/cppcheck.findings" || true
if [[ -s "$out/cppcheck.findings" ]]; then
  cat "$out/cppcheck.findings"
  echo "static-analysis.sh: cppcheck findings per check:"
  grep -oE '\[[^]]+\]$' "$out/cppcheck.findings" | sort | uniq -c | sort -rn
  status=1
elif grep -qiE 'error|fail' "$out/cppcheck.log"; then
  cat "$out/cppcheck.log" >&2  # cppcheck itself failed
  status=1
fi

if ((status == 0)); then echo "static-analysis.sh: no findings (clang-tidy-14, cppcheck)"; fi
exit "$status"
