#pragma once
// Checks on a file before derail reads it: the file the user named must be a regular file of a
// plausible size that nobody but its owner can change. Each refusal names the file and the rule:
//   "/etc/derail/monitor.toml: writable by group or others (mode 0664); chmod go-w it"
//
// Rules (every kind):
//  - a regular file (symbolic links are followed; a directory, FIFO, socket or device is refused:
//    a FIFO would block the reader, a device has no end);
//  - at most max_bytes(kind) bytes (an oversized file is a mistake or an attack on memory);
//  - not writable by group or others;
//  - every directory from the file up to / (of its resolved path) not writable by group or
//    others, unless it has the sticky bit (as /tmp): whoever may write a directory may replace
//    the files in it, so a locked file in an open directory is not locked. With the sticky bit,
//    only a file's owner (or the directory's owner, or root) may rename or remove it.
//  - private keys (FileKind::private_key) also must not be readable by group or others.
// Not checked: who owns the file (a root-owned configuration read by a service user is normal).
//
// Limits (max_bytes), chosen for what each kind really is, with a wide margin:
//   configuration  (monitor TOML, vehicle parameters, DDS XML)      1 MiB  (real ones: 1-10 kB)
//   map            (measured track geometry CSV, route maps)      256 MiB  (1000 km at 0.25 m: ~200 MB)
//   candump_log    (candump -l recordings)                         32 GiB  (a day of a saturated
//                   500 kbit/s bus is about 16 GiB; the replays stream it, and whoever holds a
//                   log whole bounds it in frames: derail-hil's load_whole_log)
//   security       (certificates, governance, permissions)        256 kB
//   private_key                                                    64 kB
// Host-side, not for the 200 Hz path: it allocates (the error text) and makes system calls.
#include <cstdint>
#include <string>
#include <string_view>

namespace derail::files {

enum class FileKind : std::uint8_t {
  configuration,
  map,
  candump_log,
  security,
  private_key,
};

std::string_view to_string(FileKind kind);  // "configuration", "map", ...
std::uint64_t max_bytes(FileKind kind);

struct FileCheck {
  bool ok = false;
  std::uint64_t size_bytes = 0;  // when the file could be examined
  std::string error;             // "<path>: <reason>" when !ok
};

// The rules above for the file at `path`.
FileCheck check_file(const std::string& path, FileKind kind);

// The same rules for a file already opened as `fd` (what was opened is what is checked: no race
// between the check and the open); `path` names it in the error and locates its directories.
FileCheck check_open_file(int fd, const std::string& path, FileKind kind);

}  // namespace derail::files
