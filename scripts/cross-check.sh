#!/usr/bin/env bash
# Determinism across targets. One command, exits non-zero on any mismatch:
#  1. a native release build (clang) is the x86-64 reference (DERAIL_CROSS_NATIVE_BUILD=DIR, an up-to-date
#     build of the normal configuration such as build/release after scripts/test.sh; otherwise
#     build/release is built here); its built-in curving map and the generated source of its built-in
#     contact geometries are the ones every target embeds;
#  2. the freestanding parts (model with the contact geometry and the built-in contact tables, CAN
#     codec, candump lines, monitor core, log port, CAN driver, built-in map) and the firmware image
#     (firmware/m7) for a Cortex-M7 with the double FPU
#     (DERAIL_BARE_METAL, cmake/toolchains/cortex-m7.cmake): the libraries' undefined symbols
#     checked for the heap, libm transcendentals, OS calls and exceptions
#     (tests/firmware/core_symbols_check.py); the model's golden hash under qemu-system-arm
#     (mps2-an500, semihosting); every golden replay of tests/golden/replay and every HIL scenario
#     through the whole image (scripts/m7-replay.sh, prediction on, two at a time) byte for byte
#     against the committed goldens, with its instructions per tick; the image refusing a damaged
#     map (tests/m7/rejected_map_test.sh), and the input logs derail replay refuses
#     (tests/m7/bad_log_test.sh); the test image derail-m7-model-reset raising model fault on a
#     forced model reset and latching it on a second (tests/m7/model_fault_test.sh); the test image
#     derail-m7-watchdog-stall reporting a stalled tick and reset by a hung one
#     (tests/m7/watchdog_test.sh); the image's static stack bound within its stack (scripts/m7_stack_bound.py, from GCC's .su and .ci files:
#     DERAIL_STACK_USAGE) beside the measured high water; the footprint;
#  3. `derail` for aarch64 (DERAIL_REPLAY_ONLY, cmake/toolchains/aarch64-linux-gnu.cmake) under
#     qemu-aarch64, prediction ON: every golden replay of tests/golden/replay (output log and
#     timeline) and every scenario of the HIL library offline (derail-hil run --offline with the
#     aarch64 derail: the verdicts and the golden output logs) byte for byte against the committed
#     goldens; the model's golden hash; a curving map built on aarch64 equal to the native one;
#  4. a two-channel pair across targets (docs/safety.md): for a golden replay with a curve and the
#     HIL library's CRC storm, the x86-64 master's log (derail replay --channel a) merged with the
#     input as the checker's bus; channel b on x86-64, aarch64 and the Cortex-M7 image, their output
#     logs byte for byte equal and every tick agreed; the image as channel a byte for byte the
#     x86-64 master; the image's instructions per tick alone, as checker and as master.
# Environment: DERAIL_CROSS_NATIVE_BUILD=DIR, DERAIL_CROSS_JOBS (build and emulator parallelism,
# default 2), DERAIL_CROSS_DIR_PREFIX (where the cross trees go: PREFIXcross-m7, PREFIXcross-aarch64,
# PREFIXcross-x86_64; default build/).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
start_s=$(date +%s)
scripts/install-deps.sh

jobs=${DERAIL_CROSS_JOBS:-2}
golden=$root/tests/golden
qemu_a64=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
failures=()
fail() {
  echo "cross-check: MISMATCH: $*" >&2
  failures+=("$*")
}
step() { echo "== $* ($(($(date +%s) - start_s)) s)"; }

build() {  # build DIR TARGETS... -- CMAKE ARGS...
  local dir=$1; shift
  local targets=()
  while [[ $1 != -- ]]; do targets+=("$1"); shift; done
  shift
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log" >&2; echo "cross-check: configuring $dir failed" >&2; exit 1; }
  cmake --build "$dir" -j "$jobs" --target "${targets[@]}" >"$dir.build.log" 2>&1 ||
    { tail -40 "$dir.build.log" >&2; echo "cross-check: building ${targets[*]} in $dir failed (log: $dir.build.log)" >&2; exit 1; }
}

mkdir -p "$root/build"
native=${DERAIL_CROSS_NATIVE_BUILD:-}
if [[ -z $native ]]; then
  native=$root/build/release
  step "native release build ($native)"
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$jobs" --target derail derail-hil derail_builtin_contact
fi
native=$(cd "$native" && pwd)
x86_derail=$native/bin/derail
map=$native/firmware/monitor/builtin/default.map
contact=$native/model/builtin/builtin_contact_geometries.cpp
for f in "$x86_derail" "$native/bin/derail-hil" "$map" "$contact"; do
  [[ -e $f ]] || { echo "cross-check: the native build has no $f" >&2; exit 1; }
done

prefix=${DERAIL_CROSS_DIR_PREFIX:-$root/build/}
x86=${prefix}cross-x86_64 a64=${prefix}cross-aarch64 m7=${prefix}cross-m7
step "Cortex-M7: model, codec, monitor core and built-in map ($m7)"
build "$m7" derail_model derail_can derail_monitor_vocabulary derail_monitor_core derail_builtin_map derail_candump_line derail_log_port \
  derail_m7_fdcan derail_m7 m7_one_tick m7_golden_hash derail-m7 derail-m7-model-reset derail-m7-watchdog-stall m7_board_stm32h743 -- \
  -DDERAIL_BARE_METAL=ON -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/cortex-m7.cmake" -DDERAIL_BUILTIN_MAP_FILE="$map" \
  -DDERAIL_BUILTIN_CONTACT_FILE="$contact" -DDERAIL_STACK_USAGE=ON
# The emulated hash run (~20-40 s) goes on while the rest builds and runs.
rm -f "$m7/golden_hash.status"
# Its exit status goes to a file: the throttled loops below reap background jobs in any order.
( status=0
  timeout 900 qemu-system-arm -M mps2-an500 -nographic -semihosting -kernel "$m7/tests/cross/m7_golden_hash.elf" \
    >"$m7/golden_hash.txt" 2>&1 </dev/null || status=$?
  echo "$status" >"$m7/golden_hash.status" ) &
m7_pid=$!
m7_libs=("$m7/firmware/monitor/libderail_monitor_core.a" "$m7/firmware/monitor/libderail_monitor_vocabulary.a" "$m7/io/can/libderail_can.a" "$m7/model/libderail_model.a"
         "$m7/model/libderail_contact_geometry.a" "$m7/model/builtin/libderail_builtin_contact.a"
         "$m7/firmware/monitor/libderail_builtin_map.a" "$m7/io/candump/libderail_candump_line.a"
         "$m7/firmware/log_port/libderail_log_port.a" "$m7/firmware/m7/libderail_m7_fdcan.a" "$m7/firmware/m7/libderail_m7.a")
python3 "$root/tests/firmware/core_symbols_check.py" arm-none-eabi-nm "${m7_libs[@]}" >"$m7/symbols.txt" 2>&1 ||
  fail "the Cortex-M7 core libraries need forbidden symbols: $(cat "$m7/symbols.txt")"
echo "   $(head -n1 "$m7/symbols.txt")"

step "x86-64 model golden-hash program, GCC ($x86)"
# GCC, as every cross target: the native release build (clang) gives the same hashes in its tests.
build "$x86" model_golden_hash -- -DCMAKE_CXX_COMPILER=g++ -DDERAIL_BARE_METAL=ON -DDERAIL_BUILTIN_CONTACT_FILE="$contact"
step "aarch64 derail, replay and map only ($a64)"
build "$a64" derail model_golden_hash -- -DDERAIL_REPLAY_ONLY=ON \
  -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/aarch64-linux-gnu.cmake" -DDERAIL_BUILTIN_MAP_FILE="$map" \
  -DDERAIL_BUILTIN_CONTACT_FILE="$contact"
rm -f "$a64/golden_hash.status" "$a64"/hil_offline.*.status "$a64"/replay/*.status
( status=0
  timeout 900 "${qemu_a64[@]}" "$a64/tests/cross/model_golden_hash" >"$a64/golden_hash.txt" 2>&1 </dev/null || status=$?
  echo "$status" >"$a64/golden_hash.status" ) &
a64_pid=$!
# The aarch64 derail as an executable of its own, for derail-hil.
a64_derail=$a64/derail-on-qemu
printf '#!/bin/sh\nexec qemu-aarch64 -L /usr/aarch64-linux-gnu %q "$@"\n' "$a64/bin/derail" >"$a64_derail"
chmod +x "$a64_derail"

# --- replays, prediction on -----------------------------------------------------------------------
same_bytes() {  # same_bytes WHAT A B
  cmp -s "$2" "$3" || fail "$1: $2 differs from $3 ($(cmp "$2" "$3" 2>&1 | head -n1))"
}
mkdir -p "$a64/replay"
# Every emulated run is one thread: $jobs at a time (the replays, then the HIL library in $jobs
# shares, each derail-hil with its own scenarios).
for log in "$golden"/replay/*.in.log; do
  s=$(basename "$log" .in.log)
  ( begin=$(date +%s) status=0
    "$a64_derail" replay "$log" --out "$a64/replay/$s.out.log" >"$a64/replay/$s.timeline.txt" || status=$?
    echo "$status $(($(date +%s) - begin))" >"$a64/replay/$s.status" ) &
  while (($(jobs -rp | wc -l) >= jobs + 1)); do wait -n || true; done  # + the hash runs
done
hil_scenarios=("$root"/hil/scenarios/*.toml)
hil_pids=()
for ((share = 0; share < jobs; ++share)); do
  mine=()
  for ((i = share; i < ${#hil_scenarios[@]}; i += jobs)); do mine+=("${hil_scenarios[i]}"); done
  ((${#mine[@]})) || continue
  ( status=0
    "$native/bin/derail-hil" run --offline --derail "$a64_derail" "${mine[@]}" >"$a64/hil_offline.$share.txt" 2>&1 ||
      status=$?
    echo "$status" >"$a64/hil_offline.$share.status" ) &
  hil_pids+=($!)
  while (($(jobs -rp | wc -l) >= jobs + 1)); do wait -n || true; done
done
for pid in "${hil_pids[@]}"; do wait "$pid" || true; done
for log in "$golden"/replay/*.in.log; do
  s=$(basename "$log" .in.log)
  read -r status seconds <"$a64/replay/$s.status" || status="?"
  [[ $status == 0 ]] || fail "aarch64 derail replay $s exited with $status"
  same_bytes "aarch64 $s output log vs committed golden" "$a64/replay/$s.out.log" "$golden/replay/$s.out.log"
  same_bytes "aarch64 $s timeline vs committed golden" "$a64/replay/$s.timeline.txt" "$golden/replay/$s.timeline.txt"
  echo "   replay $s on aarch64: ${seconds:-?} s"
done
step "HIL library offline with the aarch64 derail (verdicts and golden outputs)"
for ((share = 0; share < jobs; ++share)); do
  [[ -f $a64/hil_offline.$share.status ]] || continue
  if [[ $(cat "$a64/hil_offline.$share.status") != 0 ]]; then
    fail "derail-hil run --offline with the aarch64 derail: $(grep -E 'FAIL|golden|differ' "$a64/hil_offline.$share.txt" | head -n 5)"
  fi
  grep -E '^(derail-hil:|FAIL)' "$a64/hil_offline.$share.txt" | sed 's/^/   /' || true
done

step "curving map built on aarch64 = on x86-64 (reduced grid, one german-low track)"
# One generated track of one class: the irregularity's generation (the C library's cos and sin)
# and the runs over it must give the same bits on both, as the steady runs do.
map_args=(map build --grid reduced --quality german-low --quality-seeds 1 --quiet)
"$x86_derail" "${map_args[@]}" --out "$x86/reduced.map"
"$a64_derail" "${map_args[@]}" --out "$a64/reduced.map" ||
  fail "derail map build on aarch64 exited with $?"
same_bytes "curving map (reduced grid) aarch64 vs x86-64" "$a64/reduced.map" "$x86/reduced.map"

# --- model golden hash -----------------------------------------------------------------------------
step "model golden hash: x86-64, aarch64 (qemu-aarch64), Cortex-M7 (qemu-system-arm)"
"$x86/tests/cross/model_golden_hash" >"$x86/golden_hash.txt"
wait "$a64_pid" "$m7_pid" 2>/dev/null || true
a64_status=$(cat "$a64/golden_hash.status" 2>/dev/null || echo "no status")
m7_status=$(cat "$m7/golden_hash.status" 2>/dev/null || echo "no status")
[[ $a64_status == 0 ]] || fail "qemu-aarch64 run of model_golden_hash exited with $a64_status: $(head -c 300 "$a64/golden_hash.txt")"
[[ $m7_status == 0 ]] || fail "qemu-system-arm run of m7_golden_hash.elf exited with $m7_status: $(head -c 300 "$m7/golden_hash.txt")"
hash_of() { awk -v f="$2" '$1 == f { print $2 }' "$1"; }
printf '%-26s %-18s %-18s %-18s %-18s\n' "golden file" committed x86-64 aarch64 cortex-m7
for file in model_60s_heuristic.fnv1a model_60s_linear.fnv1a; do
  want=$(head -n1 "$golden/$file")
  got_x86=$(hash_of "$x86/golden_hash.txt" "$file")
  got_a64=$(hash_of "$a64/golden_hash.txt" "$file")
  got_m7=$(hash_of "$m7/golden_hash.txt" "$file")
  printf '%-26s %-18s %-18s %-18s %-18s\n' "$file" "$want" "${got_x86:--}" "${got_a64:--}" "${got_m7:--}"
  [[ $got_x86 == "$want" ]] || fail "$file: x86-64 gives '${got_x86}', committed '$want'"
  [[ $got_a64 == "$want" ]] || fail "$file: aarch64 gives '${got_a64}', committed '$want'"
  [[ $got_m7 == "$want" ]] || fail "$file: Cortex-M7 gives '${got_m7}', committed '$want'"
done

# --- the whole monitor on the Cortex-M7: every golden scenario, prediction on ----------------------
step "Cortex-M7 image: every golden replay and HIL scenario through scripts/m7-replay.sh ($jobs at a time)"
export DERAIL_M7_NATIVE_BUILD=$native DERAIL_M7_BUILD=$m7 DERAIL_M7_NO_BUILD=1
mkdir -p "$m7/replay"
# The HIL scenarios as `derail-hil run --offline` replays them: its input log (interface-down
# spans removed) and its merged monitor configuration, kept by the native run.
rm -rf "$m7/hil"
"$native/bin/derail-hil" run --offline --keep "$m7/hil" "$root"/hil/scenarios/*.toml >"$m7/hil_native.txt" 2>&1 ||
  fail "derail-hil run --offline (native, for the Cortex-M7 inputs): $(grep -E 'FAIL' "$m7/hil_native.txt" | head -n 3)"
m7_runs=()  # NAME|INPUT|GOLDEN|CONFIG
for log in "$golden"/replay/*.in.log; do
  s=$(basename "$log" .in.log)
  m7_runs+=("$s|$log|$golden/replay/$s.out.log|")
done
for scenario in "$root"/hil/scenarios/*.toml; do
  s=$(basename "$scenario" .toml)
  # A pair's scenario has no output golden of a monitor alone: its verdicts are the pair's.
  [[ -f $root/hil/scenarios/$s.out.log ]] || { echo "   Cortex-M7: $s has no output golden (a pair's scenario), not replayed"; continue; }
  config=""
  [[ ! -f $m7/hil/$s.monitor.toml ]] || config=$m7/hil/$s.monitor.toml
  m7_runs+=("hil_$s|$m7/hil/$s.in.log|$root/hil/scenarios/$s.out.log|$config")
done
m7_begin=$(date +%s)
for run in "${m7_runs[@]}"; do
  IFS='|' read -r s in_log golden_log config <<<"$run"
  args=("$in_log" "$m7/replay/$s.out.log" --name "$s" --ticks "$m7/replay/$s.ticks.bin")
  [[ -z $config ]] || args+=(--config "$config")
  ( status=0; "$root/scripts/m7-replay.sh" "${args[@]}" >"$m7/replay/$s.txt" 2>&1 || status=$?; echo "$status" >"$m7/replay/$s.status" ) &
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
done
wait
for run in "${m7_runs[@]}"; do
  IFS='|' read -r s in_log golden_log config <<<"$run"
  status=$(cat "$m7/replay/$s.status" 2>/dev/null || echo "?")
  if [[ $status != 0 ]]; then
    fail "Cortex-M7 replay $s exited with $status: $(tail -n 3 "$m7/replay/$s.txt")"
    continue
  fi
  same_bytes "Cortex-M7 $s output log vs committed golden" "$m7/replay/$s.out.log" "$golden_log"
  sed 's/^m7-replay /   /' "$m7/replay/$s.txt"
done
echo "   Cortex-M7 replays: ${#m7_runs[@]} scenarios in $(($(date +%s) - m7_begin)) s"
step "Cortex-M7 image: the static stack bound (scripts/m7_stack_bound.py) beside the measured high water"
m7_high=$( (grep -ho 'stack high water [0-9]*' "$m7"/replay/*.txt || true) | awk '$4 > m { m = $4 } END { print m + 0 }')
python3 "$root/scripts/m7_stack_bound.py" --tables "$root/firmware/m7/stack_bound.json" \
  --elf "$m7/firmware/m7/derail-m7.elf" --map "$m7/firmware/m7/derail-m7.map" --measured "$m7_high" \
  >"$m7/stack_bound.txt" 2>&1 || fail "the Cortex-M7 stack bound: $(tail -n 3 "$m7/stack_bound.txt")"
grep -E '^bound' "$m7/stack_bound.txt" | sed 's/^/   /' || true
step "Cortex-M7 image refuses a damaged map or settings block at start-up"
"$root/tests/m7/rejected_map_test.sh" >"$m7/rejected_map.txt" 2>&1 ||
  fail "tests/m7/rejected_map_test.sh: $(tail -n 5 "$m7/rejected_map.txt")"
tail -n 1 "$m7/rejected_map.txt"
step "Cortex-M7 test image: a forced model reset raises model fault, a second within 10 s latches it"
"$root/tests/m7/model_fault_test.sh" >"$m7/model_fault.txt" 2>&1 ||
  fail "tests/m7/model_fault_test.sh: $(tail -n 5 "$m7/model_fault.txt")"
tail -n 1 "$m7/model_fault.txt"
step "Cortex-M7 watchdog: never trips on a sound run; a stalled tick is reported (MH_Fault 4), a hung one resets"
DERAIL_M7_BUILD=$m7 "$root/tests/m7/watchdog_test.sh" >"$m7/watchdog.txt" 2>&1 ||
  fail "tests/m7/watchdog_test.sh: $(tail -n 5 "$m7/watchdog.txt")"
tail -n 1 "$m7/watchdog.txt"
step "Cortex-M7 image refuses the input logs derail replay refuses, in the same words"
"$root/tests/m7/bad_log_test.sh" >"$m7/bad_log.txt" 2>&1 ||
  fail "tests/m7/bad_log_test.sh: $(tail -n 5 "$m7/bad_log.txt")"
tail -n 1 "$m7/bad_log.txt"

# --- a two-channel pair across targets: channel b of each against the x86-64 master ---------------
step "two-channel pair: channel b on x86-64, aarch64 and Cortex-M7 against the x86-64 master; channel a on Cortex-M7"
# The pair's image, built on its own: the core's pair queues decide whether it fits the RAM (README).
cmake --build "$m7" -j "$jobs" --target derail-m7-pair >"$m7.pair.build.log" 2>&1 ||
  fail "derail-m7-pair does not link: $(grep -o "region .RAM' overflowed by [0-9]* bytes" "$m7.pair.build.log" ||
    tail -n 3 "$m7.pair.build.log")"
"$root/scripts/cross-check-pair.sh" "$x86_derail" "$a64_derail" "$m7" \
  "overspeed_into_curve_300|$golden/replay/overspeed_into_curve_300.in.log||$m7/replay/overspeed_into_curve_300.ticks.bin" \
  "crc_storm|$m7/hil/crc_storm.in.log|$m7/hil/crc_storm.monitor.toml|$m7/replay/hil_crc_storm.ticks.bin" \
  >"$m7/pair.txt" 2>&1 || fail "the pair across targets: $(grep -E 'MISMATCH|failed|exited' "$m7/pair.txt" | head -n 5)"
sed 's/^/   /' "$m7/pair.txt"
pair_high=$( (grep -ho 'stack high water [0-9]*' "$m7"/pair/*.m7.txt || true) | awk '$4 > m { m = $4 } END { print m + 0 }')
python3 "$root/scripts/m7_stack_bound.py" --tables "$root/firmware/m7/stack_bound.json" \
  --elf "$m7/firmware/m7/derail-m7-pair.elf" --map "$m7/firmware/m7/derail-m7-pair.map" --measured "$pair_high" \
  >"$m7/stack_bound_pair.txt" 2>&1 || fail "the Cortex-M7 pair image's stack bound: $(tail -n 3 "$m7/stack_bound_pair.txt")"
grep -E '^bound' "$m7/stack_bound_pair.txt" | sed 's/^/   derail-m7-pair: /' || true

# --- Cortex-M7 footprint -----------------------------------------------------------------------
step "Cortex-M7 footprint (arm-none-eabi-size; -O3, as the Release build)"
for lib in "${m7_libs[@]}"; do
  arm-none-eabi-size -t "$lib" | tail -n1 |
    awk -v n="$(basename "$lib")" '{ printf "%-28s text %7d  data %5d  bss %5d\n", n, $1, $2, $3 }'
done
elf=$m7/tests/cross/m7_one_tick.elf
arm-none-eabi-size "$elf" | tail -n1 |
  awk '{ printf "one-tick program (linked):   text %d  data %d  bss %d  (the bss includes the 32 KiB stack)\n", $1, $2, $3 }'
for image in derail-m7 m7_board_stm32h743; do
  arm-none-eabi-size "$m7/firmware/m7/$image.elf" | tail -n1 |
    awk -v n="$image" '{ printf "%-28s flash %7d (text %d + data %d)  RAM %6d (data + bss + the 32 KiB stack)\n", n, $1 + $2, $1, $2, $2 + $3 }'
done
timeout 120 qemu-system-arm -M mps2-an500 -nographic -semihosting -kernel "$elf" </dev/null >"$m7/one_tick.txt" 2>&1 ||
  fail "m7_one_tick.elf under qemu-system-arm exited with $?: $(head -c 300 "$m7/one_tick.txt")"

step "cross-check finished"
if ((${#failures[@]})); then
  echo "cross-check: ${#failures[@]} mismatch(es):" >&2
  printf '  - %s\n' "${failures[@]}" >&2
  exit 1
fi
echo "cross-check: x86-64, aarch64 and Cortex-M7 agree bit for bit (prediction on)"
