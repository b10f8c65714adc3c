#!/usr/bin/env bash
# Determinism across targets (issue 7). One command, exits non-zero on any mismatch:
#  1. builds the model, the monitor and `derail replay` for x86-64 and aarch64 (DERAIL_REPLAY_ONLY,
#     cmake/toolchains/aarch64-linux-gnu.cmake) and the model for a Cortex-M7 with the double FPU
#     (DERAIL_MODEL_ONLY, cmake/toolchains/cortex-m7.cmake), in build/cross-*;
#  2. model golden hash (tests/cross/model_golden_hash: the 60 s runs of tests/model/golden_hash_test)
#     on x86-64, on aarch64 under qemu-aarch64 and on the Cortex-M7 under qemu-system-arm
#     (mps2-an500, semihosting), each against the committed tests/golden/model_60s_*.fnv1a;
#  3. `derail replay` of golden scenarios: x86-64 against the committed goldens (prediction on), and
#     aarch64 under qemu-aarch64 against x86-64 byte for byte with the prediction off
#     (tests/cross/replay_without_prediction.toml): the curving map's start-up build, ~5 s natively,
#     takes over 10 minutes emulated. DERAIL_CROSS_PREDICTION=1 also runs aarch64 with the prediction
#     on against the committed goldens (slow);
#  4. the Cortex-M7 footprint (arm-none-eabi-size): the model library, and a linked program that runs
#     one tick (tests/cross/cortex_m7_one_tick_main.cpp), which must also run under qemu-system-arm.
# Environment: DERAIL_CROSS_SCENARIOS (default "straight_cruise_300 overspeed_into_curve_300"),
# DERAIL_CROSS_JOBS (build parallelism, default 2), DERAIL_CROSS_PREDICTION=1, and
# DERAIL_CROSS_NATIVE_BUILD=DIR: an up-to-date native build of the normal configuration (CI: build/release
# after scripts/test.sh) whose firmware/derail is the x86-64 reference, instead of building a
# replay-only x86-64 derail here (saves about a third of the run time).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
start_s=$(date +%s)
scripts/install-deps.sh

jobs=${DERAIL_CROSS_JOBS:-2}
scenarios=${DERAIL_CROSS_SCENARIOS:-"straight_cruise_300 overspeed_into_curve_300"}
golden=$root/tests/golden
no_prediction=$root/tests/cross/replay_without_prediction.toml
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

x86=$root/build/cross-x86_64 a64=$root/build/cross-aarch64 m7=$root/build/cross-m7
mkdir -p "$root/build"
step "Cortex-M7 model library and bare-metal programs ($m7)"
build "$m7" derail_model m7_one_tick m7_golden_hash -- -DDERAIL_MODEL_ONLY=ON \
  -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/cortex-m7.cmake"
# The emulated hash runs (~20-40 s each) go on while the rest builds and runs.
timeout 900 qemu-system-arm -M mps2-an500 -nographic -semihosting -kernel "$m7/tests/cross/m7_golden_hash.elf" \
  >"$m7/golden_hash.txt" 2>&1 </dev/null &
m7_pid=$!
if [[ -n ${DERAIL_CROSS_NATIVE_BUILD:-} ]]; then
  x86_derail=$(cd "$DERAIL_CROSS_NATIVE_BUILD" && pwd)/firmware/derail
  [[ -x $x86_derail ]] || { echo "cross-check: DERAIL_CROSS_NATIVE_BUILD: no $x86_derail" >&2; exit 1; }
  x86=$root/build/cross-x86_64-model
  step "x86-64 model-only build ($x86; derail from $DERAIL_CROSS_NATIVE_BUILD)"
  build "$x86" model_golden_hash -- -DDERAIL_MODEL_ONLY=ON
else
  x86_derail=$x86/firmware/derail
  step "x86-64 replay-only build ($x86)"
  build "$x86" derail model_golden_hash -- -DDERAIL_REPLAY_ONLY=ON
fi
step "aarch64 replay-only build ($a64)"
build "$a64" derail model_golden_hash -- -DDERAIL_REPLAY_ONLY=ON \
  -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/aarch64-linux-gnu.cmake"
timeout 900 "${qemu_a64[@]}" "$a64/tests/cross/model_golden_hash" >"$a64/golden_hash.txt" 2>&1 </dev/null &
a64_pid=$!

# --- replays -----------------------------------------------------------------------------------
same_bytes() {  # same_bytes WHAT A B
  cmp -s "$2" "$3" || fail "$1: $2 differs from $3 ($(cmp "$2" "$3" 2>&1 | head -n1))"
}
replay() {  # replay OUTDIR NAME SCENARIO CONFIG|"" DERAIL...: writes NAME.out.log and NAME.timeline.txt
  local out=$1 name=$2 scenario=$3 config=$4; shift 4
  local extra=() begin status=0
  [[ -n $config ]] && extra=(--config "$config")
  begin=$(date +%s)
  "$@" replay "$golden/replay/$scenario.in.log" --out "$out/$name.out.log" "${extra[@]}" >"$out/$name.timeline.txt" ||
    status=$?
  ((status == 0)) || fail "derail replay $scenario ($name, $*) exited with $status"
  echo "   $name: $(($(date +%s) - begin)) s"
}
mkdir -p "$x86/replay" "$a64/replay"
for s in $scenarios; do
  step "replay $s"
  replay "$x86/replay" "$s" "$s" "" "$x86_derail"
  same_bytes "x86-64 $s out.log vs committed golden" "$x86/replay/$s.out.log" "$golden/replay/$s.out.log"
  same_bytes "x86-64 $s timeline vs committed golden" "$x86/replay/$s.timeline.txt" "$golden/replay/$s.timeline.txt"
  replay "$x86/replay" "$s.no_prediction" "$s" "$no_prediction" "$x86_derail"
  replay "$a64/replay" "$s.no_prediction" "$s" "$no_prediction" "${qemu_a64[@]}" "$a64/firmware/derail"
  for kind in out.log timeline.txt; do
    same_bytes "aarch64 vs x86-64 $s (prediction off) $kind" "$a64/replay/$s.no_prediction.$kind" \
      "$x86/replay/$s.no_prediction.$kind"
  done
  if [[ ${DERAIL_CROSS_PREDICTION:-0} == 1 ]]; then
    replay "$a64/replay" "$s" "$s" "" "${qemu_a64[@]}" "$a64/firmware/derail"
    for kind in out.log timeline.txt; do
      same_bytes "aarch64 $s $kind vs committed golden" "$a64/replay/$s.$kind" "$golden/replay/$s.$kind"
    done
  fi
done

# --- model golden hash -------------------------------------------------------------------------
step "model golden hash: x86-64, aarch64 (qemu-aarch64), Cortex-M7 (qemu-system-arm)"
"$x86/tests/cross/model_golden_hash" >"$x86/golden_hash.txt"
a64_status=0 m7_status=0
wait "$a64_pid" || a64_status=$?
wait "$m7_pid" || m7_status=$?
((a64_status == 0)) || fail "qemu-aarch64 run of model_golden_hash exited with $a64_status: $(head -c 300 "$a64/golden_hash.txt")"
((m7_status == 0)) || fail "qemu-system-arm run of m7_golden_hash.elf exited with $m7_status: $(head -c 300 "$m7/golden_hash.txt")"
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

# --- Cortex-M7 footprint -----------------------------------------------------------------------
step "Cortex-M7 footprint (arm-none-eabi-size; -O3, as the Release build)"
arm-none-eabi-size -t "$m7/model/libderail_model.a" | tail -n1 |
  awk '{ printf "model library (all objects): text %d  data %d  bss %d  -> flash %d B, static RAM %d B\n", $1, $2, $3, $1 + $2, $2 + $3 }'
elf=$m7/tests/cross/m7_one_tick.elf
arm-none-eabi-size "$elf" | tail -n1 |
  awk '{ printf "one-tick program (linked):   text %d  data %d  bss %d  (bss holds the 16 KiB stack)\n", $1, $2, $3 }'
arm-none-eabi-size -A "$elf" | awk '
  $1 == ".text" || $1 == ".ARM.exidx" { flash += $2 } $1 == ".data" { data = $2 } $1 == ".bss" { bss = $2 } $1 == ".stack" { stack = $2 }
  END { printf "  -> flash %d B (text + data), RAM %d B (data + bss) + %d B stack\n", flash + data, data + bss, stack }'
vehicle_hex=$(arm-none-eabi-nm -S -C "$elf" | awk '/::vehicle$/ { print $2 }')
echo "  of which the Vehicle object (state, RK4 workspace, dynamics, output): $((16#${vehicle_hex:-0})) B"
timeout 120 qemu-system-arm -M mps2-an500 -nographic -semihosting -kernel "$elf" </dev/null >"$m7/one_tick.txt" 2>&1 ||
  fail "m7_one_tick.elf under qemu-system-arm exited with $?: $(head -c 300 "$m7/one_tick.txt")"

step "cross-check finished"
if ((${#failures[@]})); then
  echo "cross-check: ${#failures[@]} mismatch(es):" >&2
  printf '  - %s\n' "${failures[@]}" >&2
  exit 1
fi
echo "cross-check: x86-64, aarch64 and Cortex-M7 agree bit for bit"
