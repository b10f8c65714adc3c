// File checks before reading: see file_checks.hpp for the rules and the limits.
#include "derail/files/file_checks.hpp"

#include <sys/stat.h>

#include <array>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace derail::files {
namespace {

constexpr std::uint64_t kKiB = 1024;
constexpr std::uint64_t kMiB = 1024 * kKiB;
constexpr std::uint64_t kGiB = 1024 * kMiB;

// Each kind's name and size limit, indexed by its value.
struct KindRow {
  std::string_view name;
  std::uint64_t max_bytes;
};
constexpr std::array<KindRow, 5> kKinds{{
    {"configuration", 1 * kMiB},
    {"map", 256 * kMiB},
    {"candump log", 32 * kGiB},
    {"security", 256 * kKiB},
    {"private key", 64 * kKiB},
}};
static_assert(kKinds.size() == static_cast<std::size_t>(FileKind::private_key) + 1, "a row for every FileKind");

// The kind's row; nullptr for a value outside the enum.
const KindRow* row_of(FileKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  return i < kKinds.size() ? &kKinds[i] : nullptr;
}

std::string mode_text(mode_t mode) {
  char text[8];
  (void)std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));  // at most 4 digits: fits
  return text;
}

std::string size_text(std::uint64_t bytes) {
  if (bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  if (bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + " bytes";
}

const char* type_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

FileCheck refuse(const std::string& path, const std::string& why) {
  FileCheck r;
  r.error = path + ": " + why;
  return r;
}

FileCheck check_stat(const struct stat& st, const std::string& path, FileKind kind) {
  if (!S_ISREG(st.st_mode)) {
    return refuse(
        path, std::string("is ") + type_name(st.st_mode) + ", not a regular " + std::string(to_string(kind)) + " file");
  }
  FileCheck r;
  r.size_bytes = static_cast<std::uint64_t>(st.st_size);
  if (r.size_bytes > max_bytes(kind)) {
    r.error = path + ": " + std::to_string(r.size_bytes) + " bytes, larger than the " + size_text(max_bytes(kind)) +
              " allowed for a " + std::string(to_string(kind)) + " file";
    return r;
  }
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
    r.error = path + ": writable by group or others (mode " + mode_text(st.st_mode) + "); remove that with chmod go-w";
    return r;
  }
  if (kind == FileKind::private_key && (st.st_mode & (S_IRGRP | S_IROTH)) != 0) {
    r.error =
        path + ": private key readable by group or others (mode " + mode_text(st.st_mode) + "); make it chmod 0600";
    return r;
  }
  r.ok = true;
  return r;
}

// Every directory from the resolved file's up to /: none writable by group or others unless
// sticky. Empty when fine, else the error.
std::string check_directories(const std::string& path) {
  const std::unique_ptr<char, decltype(&std::free)> resolved(::realpath(path.c_str(), nullptr), &std::free);
  if (!resolved) {
    return path + ": cannot resolve its directories: " + std::strerror(errno);
  }
  std::string dir(resolved.get());
  for (;;) {
    const std::size_t slash = dir.find_last_of('/');
    if (slash == std::string::npos) break;
    dir.resize(slash == 0 ? 1 : slash);
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) {
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): an error message, built once
      return path + ": cannot examine directory '" + dir + "': " + std::strerror(errno);
    }
    if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0 && (st.st_mode & S_ISVTX) == 0) {
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): an error message, built once
      return path + ": directory '" + dir + "' is writable by group or others (mode " + mode_text(st.st_mode) +
             ") without the sticky bit, so the file could be replaced; " + "remove that with chmod go-w";
    }
    if (dir == "/") break;
  }
  return {};
}

// What stat or fstat said of the file, then the directories above it.
FileCheck check_examined(const struct stat& st, const std::string& path, FileKind kind) {
  FileCheck r = check_stat(st, path, kind);
  if (!r.ok) return r;
  if (std::string e = check_directories(path); !e.empty()) {
    r.ok = false;
    r.error = std::move(e);
  }
  return r;
}

}  // namespace

std::string_view to_string(FileKind kind) {
  const KindRow* row = row_of(kind);
  return row != nullptr ? row->name : "unknown";
}

std::uint64_t max_bytes(FileKind kind) {
  const KindRow* row = row_of(kind);
  return row != nullptr ? row->max_bytes : 0;
}

FileCheck check_file(const std::string& path, FileKind kind) {
  if (path.empty()) return refuse("(empty path)", "no file named");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return refuse(path, std::string("cannot examine: ") + std::strerror(errno));
  return check_examined(st, path, kind);
}

FileCheck check_open_file(int fd, const std::string& path, FileKind kind) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return refuse(path, std::string("cannot examine: ") + std::strerror(errno));
  return check_examined(st, path, kind);
}

}  // namespace derail::files
