#!/usr/bin/env bash
# Builds the libFuzzer targets and runs each for a bounded time on a fresh copy of its seed corpus,
# under `nice -n 10`.
#  - can_frame_decode_fuzz and candump_line_fuzz are compiled here with clang straight from their
#    sources (seconds: the ctest fuzz_smoke runs them);
#  - the file targets (replay_log_fuzz, monitor_config_fuzz, curving_map_fuzz, settings_block_fuzz,
#    contact_table_fuzz, profile_csv_fuzz, irregularity_csv_fuzz, scenario_toml_fuzz) link the real
#    libraries: they are built by CMake in the `fuzz` preset (configured here when build/fuzz has
#    no cache yet; the first build takes minutes), binaries in build/fuzz/bin/fuzz/.
#
#   tests/fuzz/run-fuzzers.sh [SECONDS]      default 60 s per target
#
# Environment:
#   CXX              clang++ for the two source-built targets (default clang++-14, else clang++)
#   FUZZ_BUILD_DIR   corpus copies, logs, artifacts, source-built binaries (default <repo>/build/fuzz-runs)
#   FUZZ_PRESET_DIR  the fuzz preset's build tree (default <repo>/build/fuzz, the preset's binaryDir)
#   FUZZ_TARGETS     space-separated subset (default: every target)
#   FUZZ_JOBS=N      run N targets at a time (default 1; FUZZ_PARALLEL=1 means 2)
#   FUZZ_MERGE=1     afterwards, minimise seeds + new inputs into tests/fuzz/corpus/<target>/
#                    (libFuzzer -merge=1: only inputs that add coverage are kept)
#   FUZZ_ARGS        extra libFuzzer arguments
# Exit status: 0 no finding; 1 a crash, sanitizer report, leak, timeout or invariant violation
# (the reproducer is in $FUZZ_BUILD_DIR/artifacts/), or a build failure; 2 clang++ or the
# libFuzzer runtime missing; 64 bad usage.
# The seed corpora in tests/fuzz/corpus/ are only read (unless FUZZ_MERGE=1): new inputs go to the
# copies.
set -uo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
seconds=${1:-60}
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 [SECONDS]  (a positive whole number, default 60)" >&2
  exit 64
fi
build=${FUZZ_BUILD_DIR:-$repo/build/fuzz-runs}
preset_dir=${FUZZ_PRESET_DIR:-$repo/build/fuzz}
source_targets="can_frame_decode_fuzz candump_line_fuzz"
cmake_targets="replay_log_fuzz monitor_config_fuzz curving_map_fuzz settings_block_fuzz contact_table_fuzz
               profile_csv_fuzz irregularity_csv_fuzz scenario_toml_fuzz"
targets=${FUZZ_TARGETS:-$source_targets $cmake_targets}
jobs=${FUZZ_JOBS:-1}
[[ "${FUZZ_PARALLEL:-0}" == 1 && -z "${FUZZ_JOBS:-}" ]] && jobs=2
if ! [[ "$jobs" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: FUZZ_JOBS must be a positive whole number" >&2
  exit 64
fi
is_cmake_target() { [[ " $(echo $cmake_targets) " == *" $1 "* ]]; }
binary() { if is_cmake_target "$1"; then echo "$preset_dir/bin/fuzz/$1"; else echo "$build/bin/$1"; fi; }
# Longest input per target: the structure-aware decoders need room for a few hundred lines or edits.
max_len() {
  case "$1" in
    can_frame_decode_fuzz|candump_line_fuzz) echo 1024 ;;
    curving_map_fuzz) echo 16384 ;;
    *) echo 8192 ;;
  esac
}

if [[ -n "${CXX:-}" ]]; then
  cxx=$CXX
elif command -v clang++-14 >/dev/null 2>&1; then
  cxx=clang++-14
else
  cxx=clang++
fi
if ! command -v "$cxx" >/dev/null 2>&1 || ! "$cxx" --version 2>/dev/null | grep -qi clang; then
  echo "error: clang++ not found (tried '$cxx'); the fuzz targets need clang with libFuzzer:" >&2
  echo "       apt-get install -y clang-14 libclang-rt-14-dev   (or set CXX=/path/to/clang++)" >&2
  exit 2
fi
fuzzer_rt="$("$cxx" -print-resource-dir)/lib/linux/libclang_rt.fuzzer-$(uname -m).a"
if [[ ! -f "$fuzzer_rt" ]]; then
  echo "error: libFuzzer runtime missing for $cxx ($fuzzer_rt):" >&2
  echo "       apt-get install -y libclang-rt-14-dev" >&2
  exit 2
fi

flags=(-std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -ffp-contract=off -Wall -Wextra)
can_sources=(io/can/src/e2e_receiver.cpp io/can/src/frame_codec.cpp io/can/src/input_decoder.cpp
             io/can/src/message_codec.cpp io/can/src/signal_codec.cpp io/can/src/to_string.cpp
             firmware/monitor/src/vocabulary/alert_level.cpp firmware/monitor/src/vocabulary/criterion.cpp
             firmware/monitor/src/vocabulary/monitor_fault.cpp firmware/monitor/src/vocabulary/safe_speed_source.cpp)
candump_sources=(io/candump/src/line_parser.cpp io/candump/src/line_format.cpp
                 io/candump/src/frame_check.cpp io/candump/src/logged_frame.cpp
                 io/candump/src/can_frame_conversion.cpp)

mkdir -p "$build/bin" "$build/logs" "$build/artifacts" "$build/corpus"

compile() {
  local target=$1
  local -a sources
  case "$target" in
    can_frame_decode_fuzz) sources=("${can_sources[@]}") ;;
    candump_line_fuzz) sources=("${candump_sources[@]}") ;;
    *) if is_cmake_target "$target"; then return 0; fi
       echo "error: unknown fuzz target '$target'" >&2; return 1 ;;
  esac
  echo "== compile $target ($cxx)"
  (cd "$repo" && "$cxx" "${flags[@]}" -Iio/can/include -Iio/candump/include -Ifirmware/monitor/include \
      "tests/fuzz/$target.cpp" "${sources[@]}" -o "$build/bin/$target")
}

# Runs one target; its output goes to $build/logs/<target>.log.
run_one() {
  local target=$1
  local corpus=$build/corpus/$target
  rm -rf "$corpus"
  mkdir -p "$corpus"
  if ! cp -R "$repo/tests/fuzz/corpus/$target/." "$corpus/"; then
    echo "error: no seed corpus tests/fuzz/corpus/$target" >&2
    return 1
  fi
  rm -f "$build/artifacts/$target-"*
  local started
  started=$(date +%s)
  # UBSan reports are fatal (-fno-sanitize-recover) and leaks count as findings.
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
    nice -n 10 "$(binary "$target")" -max_total_time="$seconds" -timeout=10 -max_len="$(max_len "$target")" \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
      ${FUZZ_ARGS:-} "$corpus" >"$build/logs/$target.log" 2>&1
  local rc=$?
  echo $(( $(date +%s) - started )) >"$build/logs/$target.secs"
  return $rc
}

# Seeds + this run's inputs, minimised (-merge=1), become the committed corpus.
merge_one() {
  local target=$1
  local merged=$build/merged/$target
  rm -rf "$merged"
  mkdir -p "$merged"
  nice -n 10 "$(binary "$target")" -merge=1 -max_len="$(max_len "$target")" "$merged" \
    "$repo/tests/fuzz/corpus/$target" "$build/corpus/$target" >"$build/logs/$target.merge.log" 2>&1 || return 1
  rm -rf "$repo/tests/fuzz/corpus/$target"
  mkdir -p "$repo/tests/fuzz/corpus/$target"
  cp "$merged"/* "$repo/tests/fuzz/corpus/$target/"
  echo "== $target: corpus merged: $(ls "$merged" | wc -l) files, $(du -sk "$merged" | cut -f1) KB"
}

report() {
  local target=$1 rc=$2
  local log=$build/logs/$target.log
  local execs rate done_line artifacts
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1)
  done_line=$(grep -E '^#[0-9]+' "$log" | tail -n1)
  artifacts=$(ls "$build/artifacts/$target-"* 2>/dev/null)
  local ran
  ran=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -n1)
  [[ -z "$ran" ]] && ran=$(cat "$build/logs/$target.secs" 2>/dev/null)
  # Stopped by a finding: no final stats; the last status line has the executions so far.
  [[ -z "$execs" ]] && execs=$(grep -E '^#[0-9]+' "$log" | tail -n1 | sed 's/^#\([0-9]*\).*/\1/')
  echo "== $target: ${ran:-?} s run (asked ${seconds} s), executions: ${execs:-?} (${rate:-?}/s), exit $rc"
  echo "   final stats: ${done_line:-none}"
  if [[ $rc -ne 0 || -n "$artifacts" ]]; then
    echo "   FINDING (log $log):"
    grep -E 'ERROR:|INVARIANT VIOLATED|runtime error|SUMMARY|deadly signal|Test unit written' "$log" | head -n 20 | sed 's/^/   /'
    [[ -n "$artifacts" ]] && echo "   reproducer(s): $artifacts"
    return 1
  fi
  return 0
}

start=$(date +%s)
status=0
for t in $targets; do
  if ! compile "$t"; then
    echo "error: compiling $t failed" >&2
    exit 1
  fi
done
wanted_cmake=()
for t in $targets; do is_cmake_target "$t" && wanted_cmake+=("$t"); done
if [[ ${#wanted_cmake[@]} -gt 0 ]]; then
  if [[ ! -f "$preset_dir/CMakeCache.txt" ]]; then
    echo "== configure the fuzz preset ($preset_dir)"
    (cd "$repo" && cmake --preset fuzz -B "$preset_dir") >"$build/logs/configure.log" 2>&1 || {
      echo "error: configuring the fuzz preset failed (log $build/logs/configure.log)" >&2; exit 1; }
  fi
  echo "== build ${wanted_cmake[*]} (fuzz preset)"
  nice -n 10 cmake --build "$preset_dir" --target "${wanted_cmake[@]}" >"$build/logs/build.log" 2>&1 || {
    echo "error: building the fuzz preset failed (log $build/logs/build.log)" >&2; tail -n 20 "$build/logs/build.log" >&2; exit 1; }
fi

declare -A pids
running=()
for t in $targets; do
  while [[ ${#running[@]} -ge $jobs ]]; do
    wait -n 2>/dev/null || true
    still=()
    for r in "${running[@]}"; do kill -0 "${pids[$r]}" 2>/dev/null && still+=("$r"); done
    running=("${still[@]}")
  done
  echo "== run $t for ${seconds} s"
  rm -f "$build/logs/$t.rc"
  ( run_one "$t"; echo $? >"$build/logs/$t.rc" ) &
  pids[$t]=$!
  running+=("$t")
done
wait
declare -A rcs
for t in $targets; do rcs[$t]=$(cat "$build/logs/$t.rc" 2>/dev/null || echo 1); done
for t in $targets; do
  report "$t" "${rcs[$t]}" || status=1
done
if [[ "${FUZZ_MERGE:-0}" == 1 ]]; then
  for t in $targets; do merge_one "$t" || { echo "error: merging $t failed" >&2; status=1; }; done
fi
echo "== fuzzing finished in $(( $(date +%s) - start )) s: $([[ $status -eq 0 ]] && echo 'no findings' || echo 'FINDINGS')"
exit $status
