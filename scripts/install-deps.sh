#!/usr/bin/env bash
# Installs the Debian 12 packages derail needs, if any are missing. Runs as root, or through sudo
# when not root.
#   scripts/install-deps.sh build   what building and running `derail` needs (scripts/demo.sh)
#   scripts/install-deps.sh all     that and everything the tests need: GoogleTest, benchmarks,
#                                   and scripts/extra-packages.txt (CAN tools, user-mode Linux, DDS
#                                   tools, gnuplot, the cross compilers and qemu of the
#                                   determinism check, gcovr and llvm-cov of the coverage,
#                                   python3-can and rosidl-tools of the format tests (rosidl needs
#                                   python3-catkin-pkg and python3-empy, which its package does not
#                                   pull in);
#                                   scripts/test.sh). The default.
#   scripts/install-deps.sh SET --list   prints the set, one package a line, and installs nothing
set -euo pipefail
set_name=${1:-all}
case "$set_name" in
  build | all) ;;
  *)
    echo "usage: scripts/install-deps.sh [build|all] [--list]" >&2
    exit 2
    ;;
esac
list_only=false
if [[ "${2:-}" == --list ]]; then list_only=true; fi
# Building derail: the compilers (clang 14, the presets'; g++, which clang takes its C++ library
# from) and build tools, the header-only and shared libraries it links, Cyclone DDS with its IDL
# compiler (`derail monitor --dds`), zlib (Vector BLF logs, io/vector_log).
packages=(
  cmake ninja-build clang-14 g++ pkg-config
  libeigen3-dev libfmt-dev libcli11-dev libtomlplusplus-dev zlib1g-dev
  cyclonedds-dev cyclonedds-tools libddsc0debian
)
if [[ "$set_name" == all ]]; then
  packages+=(libgtest-dev libgmock-dev libbenchmark-dev python3)
  # The tests' extra packages, one name per line.
  here=$(cd "$(dirname "$0")" && pwd)
  if [[ -f "$here/extra-packages.txt" ]]; then
    while read -r p; do [[ -n "$p" && "$p" != \#* ]] && packages+=("$p"); done < "$here/extra-packages.txt"
  fi
fi
if $list_only; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "derail: installing missing Debian packages ($set_name): ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
