#!/usr/bin/env bash
# Every test: installs every missing Debian package the tests need (scripts/install-deps.sh all:
# the cross compilers, qemu, user-mode Linux, CAN tools, gnuplot, ...), builds derail (release
# preset) and runs its tests with ctest, then the determinism check across targets
# (scripts/cross-check.sh), then the static analysis of the product code (scripts/static-analysis.sh:
# clang-tidy-14, cppcheck), then the tests of the AddressSanitizer + UndefinedBehaviorSanitizer
# build (asan preset: clang, the product only), then the coverage of the product code with its floors
# (scripts/coverage.sh: coverage preset). The sanitizer build compiles in the background, at the lowest priority,
# while the release tests (but for the live ones) and the cross-check run: it takes what they leave
# of the cores; the coverage build follows it there, during the sanitizer tests.
# With arguments: the release build (and the GCC build of derail the live pair tests use) and
# `ctest --preset release ARGS` only (e.g. -L hil).
set -euo pipefail
cd "$(dirname "$0")/.."
stage_start=$(date +%s)
scripts/install-deps.sh all
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
# The other build of the live two-channel pair tests (hil_live_pair_*): GCC 12, derail alone, on
# the release build's built-in curving map and contact tables (the same bytes, not generated again).
cmake --preset gcc -DDERAIL_BUILTIN_MAP_FILE="$PWD/build/release/firmware/monitor/builtin/default.map" \
  -DDERAIL_BUILTIN_CONTACT_FILE="$PWD/build/release/model/builtin/builtin_contact_geometries.cpp" >/dev/null
cmake --build --preset gcc -j "$(nproc)" --target derail
# Live tests on vcan run inside user-mode Linux on this kind of machine, where a host stall can
# break a timing bound: a failed test is run once more (both runs are in the log).
if (($#)); then
  exec ctest --preset release --repeat until-pass:2 "$@"
fi

stage() {  # stage NAME: the time of the stage that ends here
  echo "== test.sh: $1 took $(($(date +%s) - stage_start)) s"
  stage_start=$(date +%s)
}
stage "installing and the release build"

# The built-in curving map and contact tables of the release build: the same bytes (the
# cross-check embeds them on every target), without running their generators under ASan.
# Its own session, so that the live tests can pause all of it (ninja gives each compiler its own
# process group, not its own session) and a failing stage stops all of it.
asan_log=build/asan.build.log
coverage_log=build/coverage.build.log
asan_done=build/asan.build.status
rm -f "$asan_done"
# A new session is a new scheduling autogroup where the kernel has them: its niceness is the
# group's, or the build would share the cores half and half with the stages in front of it.
# The coverage build follows in the same session (the same pauses); "$4" tells when the sanitizer
# build ended and how.
setsid bash -c 'echo 19 >/proc/self/autogroup 2>/dev/null || true
                status=0
                { cmake --preset asan -DDERAIL_BUILTIN_MAP_FILE="$1" -DDERAIL_BUILTIN_CONTACT_FILE="$2" &&
                  nice -n 19 cmake --build --preset asan -j "$(nproc)"; } >"$3" 2>&1 || status=$?
                echo "$status" >"$4"
                cmake --preset coverage >/dev/null &&
                exec nice -n 19 cmake --build --preset coverage -j "$(nproc)"' background-builds \
  "$PWD/build/release/firmware/monitor/builtin/default.map" \
  "$PWD/build/release/model/builtin/builtin_contact_geometries.cpp" "$asan_log" "$asan_done" >"$coverage_log" 2>&1 &
asan_pid=$!
trap 'pkill -CONT -s "$asan_pid"; pkill -TERM -s "$asan_pid" || true' EXIT

# Everything else first, then the live tests two at a time (each guest keeps about half a core
# busy; two of them leave the timing its margin). The sanitizer build pauses meanwhile: a host
# stall longer than a few ticks fails a live run.
ctest --preset release --repeat until-pass:2 -LE vcan
stage "release tests (not live)"
pkill -STOP -s "$asan_pid" || true
ctest --preset release --repeat until-pass:2 -L vcan
pkill -CONT -s "$asan_pid" || true
stage "live tests on vcan (the sanitizer build paused)"
DERAIL_CROSS_NATIVE_BUILD=build/release scripts/cross-check.sh
stage "cross-check"
# Here the foreground would only wait for the sanitizer build; the analysis (nice 10) takes the
# cores from it instead, and never runs beside the live tests.
scripts/static-analysis.sh build/release
stage "static analysis (clang-tidy-14, cppcheck)"

while [[ ! -s "$asan_done" ]] && kill -0 "$asan_pid" 2>/dev/null; do sleep 2; done
asan_status=$(cat "$asan_done" 2>/dev/null || echo 1)
if ((asan_status != 0)); then
  tail -n 40 "$asan_log" >&2
  echo "test.sh: the sanitizer build failed (log: $asan_log)" >&2
  exit 1
fi
stage "sanitizer build (the part after the cross-check)"
# The coverage build runs meanwhile, and pauses for the live ones. The preset's own label filter
# (long) would override a -LE: the live tests are left out by name.
asan_live=$(ctest --preset asan -N -L vcan | sed -n 's/^ *Test *#[0-9]*: //p' | paste -sd '|')
ctest --preset asan --repeat until-pass:2 -E "^(${asan_live})\$"
pkill -STOP -s "$asan_pid" || true
ctest --preset asan --repeat until-pass:2 -L vcan
pkill -CONT -s "$asan_pid" || true
stage "sanitizer tests (the coverage build paused for the live ones)"

coverage_status=0
wait "$asan_pid" || coverage_status=$?
trap - EXIT
if ((coverage_status != 0)); then
  tail -n 40 "$coverage_log" >&2
  echo "test.sh: the coverage build failed (log: $coverage_log)" >&2
  exit 1
fi
stage "coverage build (the part after the sanitizer tests)"
scripts/coverage.sh --built
stage "coverage tests, report and floors"
