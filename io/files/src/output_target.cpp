#include "derail/files/output_target.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string_view>

namespace derail::files {
namespace {

OutputTarget refuse(const std::string& path, const std::string& why) {
  OutputTarget t;
  t.error = path + ": " + why;
  return t;
}

// The names a user gives for a process's own standard streams: always meant as a stream.
bool names_standard_stream(std::string_view path) {
  for (const std::string_view prefix : {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/")}) {
    if (path.substr(0, prefix.size()) == prefix) return true;
  }
  return path == "/dev/stdout" || path == "/dev/stderr";
}

std::string link_target(const std::string& path) {
  std::array<char, 4096> buffer{};
  const ssize_t n = ::readlink(path.c_str(), buffer.data(), buffer.size() - 1);
  return n > 0 ? std::string(buffer.data(), static_cast<std::size_t>(n)) : std::string("?");
}

const char* kind_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

}  // namespace

OutputTarget classify_output_target(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) return refuse("''", "an output needs a file name");
  struct stat own {};
  if (::lstat(path.c_str(), &own) != 0) {
    if (errno == ENOENT) return {OutputTarget::Kind::replace, {}};
    return refuse(path, std::string("cannot examine it: ") + std::strerror(errno));
  }
  struct stat target = own;
  if (S_ISLNK(own.st_mode)) {
    if (::stat(path.c_str(), &target) != 0) {
      return refuse(path, "is a symbolic link to " + link_target(path) +
                              ", which does not exist: refused (name the file itself)");
    }
    const bool stream_like = S_ISCHR(target.st_mode) || S_ISFIFO(target.st_mode) || S_ISSOCK(target.st_mode);
    if (!stream_like && !names_standard_stream(path)) {
      return refuse(path, "is a symbolic link to " + link_target(path) +
                              ": refused, it would be replaced by a file (name the file itself)");
    }
  }
  for (const std::string& input : inputs) {
    struct stat in {};
    if (!input.empty() && ::stat(input.c_str(), &in) == 0 && in.st_dev == target.st_dev && in.st_ino == target.st_ino &&
        S_ISREG(target.st_mode)) {
      return refuse(path, "is also an input of this run (" + input + "): refused, it would be overwritten while read");
    }
  }
  if (S_ISLNK(own.st_mode)) {
    if (S_ISREG(target.st_mode) || S_ISCHR(target.st_mode) || S_ISFIFO(target.st_mode) || S_ISSOCK(target.st_mode)) {
      return {OutputTarget::Kind::stream, {}};
    }
    return refuse(path, std::string("is a symbolic link to ") + kind_name(target.st_mode) + ": refused");
  }
  if (S_ISREG(own.st_mode)) return {OutputTarget::Kind::replace, {}};
  if (S_ISCHR(own.st_mode) || S_ISFIFO(own.st_mode)) return {OutputTarget::Kind::stream, {}};
  return refuse(path, std::string("is ") + kind_name(own.st_mode) + ", not a file: refused");
}

}  // namespace derail::files
