#!/usr/bin/env bash
# The monitor on a Cortex-M7, replaying a candump log: the firmware image (firmware/m7) under
#   qemu-system-arm -M mps2-an500 -nographic -semihosting -icount shift=0
# The output log is byte for byte what `derail replay INPUT.log --out OUTPUT.log [--config FILE]`
# writes on x86-64 (prediction on unless the configuration turns it off).
#
#   scripts/m7-replay.sh INPUT.log OUTPUT.log [--config FILE] [--map MAP] [--ticks FILE]
#                        [--channel a|b] [--compare] [--timeout S] [--name NAME]
#
#   --config FILE  a monitor configuration (TOML). The image has no TOML reader: the host's own
#                  reader turns it into a settings block (`derail config export`: the same checks as
#                  `derail replay`, which refuses what it refuses, with its message and status 2),
#                  passed to the image through semihosting with the map file it names, if any.
#   --map MAP      a curving map file (`derail map build --config FILE --out MAP`); needed when the
#                  configuration's vehicle is not the built-in one (the built-in map is refused for
#                  it: the image sends a MonitorHealth with MH_Fault 1 and exits 2).
#   --settings F   a settings block as `derail config export` writes it, passed as it is (tests)
#   --ticks FILE   keep the per-tick instruction counts (four u32 per tick: step, poll, receive, send)
#   --channel a|b  one channel of a two-channel pair (docs/safety.md), as `derail replay --channel`:
#                  a the master, b the checker (INPUT then holds the master's records), run by the
#                  image derail-m7-pair; its pair line (records, ticks agreed, the verdict) is
#                  printed after the summary
#   --compare      also run `derail replay` natively and compare the two output logs
#   --timeout S    limit for the emulator (default 900 s)
#   --name NAME    the run's name in the summary (default: INPUT's file name)
# Prints one summary line: frames in/out, ticks, the monitor's instructions per tick (p50, p99, max:
# the tick and the frames' decoding, without the log port's own text work), flash, RAM and the
# stack's high-water mark. Exits non-zero on any failure: the image's status (2: an input, settings
# block or map it cannot take; 3: a CPU fault), 1 for the script's own failures or a mismatch.
# Environment: DERAIL_M7_NATIVE_BUILD (default build/release), DERAIL_M7_BUILD (default
# build/cross-m7), DERAIL_M7_JOBS (default 2), DERAIL_M7_NO_BUILD=1 (use the builds as they are),
# DERAIL_M7_QEMU_ARGS (more emulator arguments: scripts/m7-profile.sh's plugin), DERAIL_M7_IMAGE
# (default derail-m7: the image target to build and run; tests name a test image, e.g.
# derail-m7-model-reset).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
die() { echo "m7-replay: $*" >&2; exit 1; }

input="" output="" config="" map="" settings="" ticks_out="" compare=0 limit=900 name="" channel=""
while (($#)); do
  case $1 in
    --config) config=$2; shift 2 ;;
    --map) map=$2; shift 2 ;;
    --settings) settings=$2; shift 2 ;;
    --ticks) ticks_out=$2; shift 2 ;;
    --channel) channel=$2; shift 2 ;;
    --compare) compare=1; shift ;;
    --timeout) limit=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    -h|--help) sed -n '2,36p' "$0"; exit 0 ;;
    -*) die "unknown option $1" ;;
    *) if [[ -z $input ]]; then input=$1; elif [[ -z $output ]]; then output=$1; else die "unexpected argument $1"; fi; shift ;;
  esac
done
[[ -n $input && -n $output ]] || die "usage: scripts/m7-replay.sh INPUT.log OUTPUT.log [--config FILE] [--map MAP] [--compare]"
[[ -r $input ]] || die "$input: cannot be read"
for f in "$config" "$map" "$settings"; do [[ -z $f || -r $f ]] || die "$f: cannot be read"; done
[[ -z $settings || -z $config ]] || die "--settings and --config exclude each other"
[[ -z $channel || $channel == a || $channel == b ]] || die "--channel $channel: must be a (the master) or b (the checker)"
input_given=$input
input=$(realpath "$input")
output=$(realpath -m "$output")
[[ -z $config ]] || config=$(realpath "$config")
[[ -z $map ]] || map=$(realpath "$map")
[[ -z $settings ]] || settings=$(realpath "$settings")
if [[ -z $name ]]; then name=$(basename "$input" .log); name=${name%.in}; fi
for tool in qemu-system-arm arm-none-eabi-g++ arm-none-eabi-nm python3; do
  command -v "$tool" >/dev/null || die "$tool is not installed (scripts/install-deps.sh)"
done

# --- builds: the native one (the built-in map, the configuration reader, the reference), then the image
jobs=${DERAIL_M7_JOBS:-2}
native=${DERAIL_M7_NATIVE_BUILD:-$root/build/release}
m7=${DERAIL_M7_BUILD:-$root/build/cross-m7}
image=${DERAIL_M7_IMAGE:-derail-m7}
[[ -z $channel || -n ${DERAIL_M7_IMAGE:-} ]] || image="derail-m7-pair"
mkdir -p "$root/build"
if [[ ${DERAIL_M7_NO_BUILD:-0} != 1 ]]; then
  if [[ ! -f $native/CMakeCache.txt ]]; then
    [[ $native == "$root/build/release" ]] || die "$native is not a configured build"
    (cd "$root" && cmake --preset release >/dev/null)
  fi
  cmake --build "$native" -j "$jobs" --target derail >"$native.m7-replay.log" 2>&1 ||
    { tail -30 "$native.m7-replay.log" >&2; die "building derail in $native failed"; }
  if [[ ! -f $m7/CMakeCache.txt ]]; then
    cmake -S "$root" -B "$m7" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDERAIL_BARE_METAL=ON \
      -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/cortex-m7.cmake" \
      -DDERAIL_BUILTIN_MAP_FILE="$native/firmware/monitor/builtin/default.map" \
      -DDERAIL_BUILTIN_CONTACT_FILE="$native/model/builtin/builtin_contact_geometries.cpp" >"$m7.configure.log" 2>&1 ||
      { cat "$m7.configure.log" >&2; die "configuring $m7 failed"; }
  fi
  cmake --build "$m7" -j "$jobs" --target "$image" >"$m7.m7-replay.log" 2>&1 ||
    { tail -30 "$m7.m7-replay.log" >&2; die "building $image in $m7 failed"; }
fi
derail=$native/bin/derail
elf=$m7/firmware/m7/$image.elf
[[ -x $derail ]] || die "no $derail"
[[ -f $elf ]] || die "no $elf"
# The image links no heap: no allocator, no operator new/delete, no sbrk (newlib's would be there
# if anything called malloc).
heap=$(arm-none-eabi-nm "$elf" | awk '$2 ~ /^[TtWw]$/ && $3 ~ /^(_?malloc|_?free|_?calloc|_?realloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|_Zn[wa].*|_Zd[la].*)$/ { print $3 }')
[[ -z $heap ]] || die "the image links heap functions: $(echo $heap)"

# --- the run, in a work directory (semihosting opens files relative to the emulator's directory)
work=$(mktemp -d "${TMPDIR:-/tmp}/m7-replay.XXXXXX")
trap 'rm -rf "$work"' EXIT
ln -s "$input" "$work/in.log"
args="in=in.log out=out.log ticks=ticks.bin"
[[ -z $channel ]] || args+=" channel=$channel"
if [[ -n $settings ]]; then
  ln -s "$settings" "$work/settings.bin"
  args+=" settings=settings.bin"
  [[ -z $map ]] || { ln -s "$map" "$work/map.bin"; args+=" map=map.bin"; }
elif [[ -n $config || -n $map ]]; then
  export_args=(config export --out "$work/settings.bin")
  [[ -z $config ]] || export_args+=(--config "$config")
  [[ -z $map ]] || export_args+=(--map "$map")
  status=0
  "$derail" "${export_args[@]}" >"$work/export.txt" 2>"$work/export.err" || status=$?
  if ((status != 0)); then
    echo "m7-replay: the configuration cannot be given to the image: $(cat "$work/export.err")" >&2
    exit "$status"
  fi
  args+=" settings=settings.bin"
  map_file=$(sed -n 's/^map=//p' "$work/export.txt")
  if [[ -n $map_file ]]; then
    ln -s "$map_file" "$work/map.bin"
    args+=" map=map.bin"
  fi
fi
begin=$(date +%s.%N)
status=0
read -r -a qemu_extra <<<"${DERAIL_M7_QEMU_ARGS:-}"
(cd "$work" && timeout "$limit" qemu-system-arm -M mps2-an500 -nographic -semihosting -icount shift=0 \
  "${qemu_extra[@]}" -kernel "$elf" -append "$args" </dev/null >console.txt 2>&1) || status=$?
wall=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$begin" "$(date +%s.%N)")
((status != 124)) || die "$name: the emulator did not finish within $limit s"
if [[ -f $work/out.log ]]; then
  mkdir -p "$(dirname "$output")"
  cp "$work/out.log" "$output.tmp.$$" && mv "$output.tmp.$$" "$output"
fi
if ((status != 0)); then
  # An input log the image refuses is reported as `derail replay` reports it: the file as given,
  # the line and the reason, status 2.
  if ((status == 2)) && grep -q '^derail-m7: in\.log: ' "$work/console.txt"; then
    sed -n 's|^derail-m7: in\.log: |m7-replay: '"$input_given"': |p' "$work/console.txt" >&2
    exit 2
  fi
  sed 's/^/m7-replay: /' "$work/console.txt" >&2
  for f in settings map; do
    [[ ! -L $work/$f.bin ]] || echo "m7-replay: ($f.bin is $(readlink "$work/$f.bin"))" >&2
  done
  echo "m7-replay: $name: the image exited with status $status" >&2
  exit "$status"
fi
[[ -z $ticks_out ]] || cp "$work/ticks.bin" "$ticks_out"

# --- the summary: the image's own line, and the per-tick counts
python3 - "$name" "$work/console.txt" "$work/ticks.bin" "$wall" <<'EOF'
import math, re, struct, sys
name, console, ticks, wall = sys.argv[1:5]
line = next((l for l in open(console) if l.startswith('derail-m7: ') and ' ticks, ' in l), None)
if line is None:
    sys.exit(f"m7-replay: {name}: no summary from the image:\n" + open(console).read())
def num(label):  # the number after (or before) a label of the image's line
    patterns = {'in': r'(\d+) frames in', 'out': r'(\d+) frames out', 'ticks': r'(\d+) ticks', 'start': r'start-up (\d+)',
                'flash': r'flash (\d+)', 'data': r'data (\d+)', 'bss': r'bss (\d+)', 'stack': r'of (\d+) bytes',
                'high': r'stack high water (\d+)'}
    return int(re.search(patterns[label], line).group(1))
data = open(ticks, 'rb').read()
records = [struct.unpack_from('<4I', data, 16 * i) for i in range(len(data) // 16)]
if not records:
    sys.exit(f"m7-replay: {name}: the image ran no tick:\n" + open(console).read())
# The instruction counter counts 40 instructions a count (instruction_counter.hpp).
monitor = sorted(40 * (step - poll + receive - send) for step, poll, receive, send in records)
whole = sorted(40 * step for step, _, _, _ in records)
rank = lambda xs, q: xs[max(0, math.ceil(q * len(xs)) - 1)]
ram = num('data') + num('bss')
print(f"m7-replay {name}: {num('in')} frames in, {num('out')} frames out, {num('ticks')} ticks; "
      f"instructions per tick p50 {rank(monitor, .5)} p99 {rank(monitor, .99)} max {monitor[-1]} "
      f"(with the log port's text work: max {whole[-1]}); start-up {num('start')}; flash {num('flash')} B, "
      f"RAM {ram} B static + stack {num('stack')} B reserved, stack high water {num('high')} B; {wall} s under qemu")
EOF
sed -n "s/^derail-m7: pair: /m7-replay $name: pair: /p" "$work/console.txt"

if ((compare)); then
  replay=("$derail" replay "$input" --out "$work/native.out.log" --quiet)
  [[ -z $config ]] || replay+=(--config "$config")
  [[ -z $map ]] || replay+=(--map "$map")
  [[ -z $channel ]] || replay+=(--channel "$channel")
  "${replay[@]}" || die "$name: derail replay exited with $?"
  cmp "$work/native.out.log" "$output" || die "$name: the Cortex-M7 output differs from derail replay's on this host"
  echo "m7-replay $name: identical to derail replay on $(uname -m)"
fi
