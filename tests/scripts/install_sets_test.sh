#!/usr/bin/env bash
# scripts/demo.sh installs only what building and running derail needs: its set (install-deps.sh
# build) holds the build tools and libraries and none of the test-only packages (cross compilers,
# qemu, user-mode Linux, GoogleTest, gnuplot, CAN tools); scripts/test.sh's set (all) holds those
# too. And demo.sh asks for the build set, test.sh (and the cross check) for all.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$("$root/scripts/install-deps.sh" build --list)
all=$("$root/scripts/install-deps.sh" all --list)
fail() { echo "FAIL: $*" >&2; exit 1; }
for p in cmake clang-14 g++ libeigen3-dev libfmt-dev libcli11-dev libtomlplusplus-dev cyclonedds-dev cyclonedds-tools; do
  grep -qx "$p" <<<"$build" || fail "the build set lacks $p"
done
for p in g++-aarch64-linux-gnu gcc-arm-none-eabi qemu-user qemu-system-arm user-mode-linux libgtest-dev gnuplot-nox can-utils; do
  grep -qx "$p" <<<"$build" && fail "the build set (scripts/demo.sh) installs $p"
  grep -qx "$p" <<<"$all" || fail "the test set lacks $p"
done
grep -q '^scripts/install-deps.sh build$' "$root/scripts/demo.sh" || fail "scripts/demo.sh does not install the build set"
grep -q '^scripts/install-deps.sh all$' "$root/scripts/test.sh" || fail "scripts/test.sh does not install the test set"
grep -q -- '--preset demo' "$root/scripts/demo.sh" || fail "scripts/demo.sh does not build the demo preset (no tests)"
echo "install sets: build $(wc -l <<<"$build") packages, all $(wc -l <<<"$all")"
