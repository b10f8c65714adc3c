#!/usr/bin/env bash
# The IDL of the ROS 2 names (io/ros2/idl) is what Debian's rosidl-tools translate the messages of
# io/ros2/derail_msgs/msg to. Without an argument: writes it (whole files, replaced at once).
# With --check: translates into a temporary directory and fails, naming the file, on any difference
# from the IDL the monitor is built with.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
package="$root/io/ros2/derail_msgs"
target="$root/io/ros2/idl/derail_msgs/msg"

command -v rosidl >/dev/null || { echo "ros2-idl: rosidl not found (scripts/install-deps.sh installs rosidl-tools)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mapfile -t messages < <(cd "$package" && ls msg/*.msg)
(cd "$package" && rosidl translate -o "$work" --to idl derail_msgs "${messages[@]}" >/dev/null)

if [[ "${1:-}" == --check ]]; then
  status=0
  for m in "${messages[@]}"; do
    idl="$(basename "$m" .msg).idl"
    if ! diff -u "$target/$idl" "$work/msg/$idl"; then
      echo "ros2-idl: io/ros2/idl/derail_msgs/msg/$idl is not what rosidl translates $m to" >&2
      status=1
    fi
  done
  extra=$(comm -13 <(cd "$work/msg" && ls | sort) <(cd "$target" && ls | sort))
  [[ -z "$extra" ]] || { echo "ros2-idl: IDL without a message: $extra" >&2; status=1; }
  [[ $status -eq 0 ]] && echo "ros2-idl: ${#messages[@]} messages translate to the IDL the monitor uses"
  exit $status
fi

mkdir -p "$target"
staged="$target.new"
rm -rf "$staged" && cp -r "$work/msg" "$staged"
rm -rf "$target" && mv "$staged" "$target"
echo "ros2-idl: wrote ${#messages[@]} IDL files into io/ros2/idl/derail_msgs/msg"
