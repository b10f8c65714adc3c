#include "derail/files/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "derail/files/output_target.hpp"
#include "derail/files/write_all.hpp"

namespace derail::files {
namespace {

std::string errno_message(const std::string& what) { return what + ": " + std::strerror(errno); }

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

AtomicFile::AtomicFile(std::string path, std::string tmp, int fd)
    : path_(std::move(path)), tmp_(std::move(tmp)), fd_(fd) {}

AtomicFile::OpenResult AtomicFile::create(const std::string& path, const std::vector<std::string>& inputs) {
  OpenResult r;
  const OutputTarget target = classify_output_target(path, inputs);
  if (target.kind == OutputTarget::Kind::refused) {
    r.error = target.error;
    return r;
  }
  if (target.kind == OutputTarget::Kind::stream) {
    // Written through: no temporary, no rename, nothing created or truncated.
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
      r.error = errno_message("cannot open " + path);
      return r;
    }
    r.file.reset(new AtomicFile(path, "", fd));
    return r;
  }
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    r.error = errno_message("cannot create " + tmp);
    return r;
  }
  r.file.reset(new AtomicFile(path, std::move(tmp), fd));
  return r;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
}

bool AtomicFile::write(std::string_view bytes) {
  if (!error_.empty()) return false;
  if (fd_ < 0) {
    error_ = path_ + ": already committed";
    return false;
  }
  if (!write_all(fd_, bytes.data(), bytes.size())) {
    error_ = errno_message("cannot write " + (tmp_.empty() ? path_ : tmp_));
    return false;
  }
  return true;
}

std::string AtomicFile::commit() {
  std::string error = error_;
  if (error.empty() && fd_ < 0) error = path_ + ": already committed";
  const bool stream = tmp_.empty();
  if (error.empty() && !stream && ::fsync(fd_) != 0) error = errno_message("cannot sync " + tmp_);
  if (fd_ >= 0 && ::close(fd_) != 0 && error.empty()) error = errno_message("cannot close " + (stream ? path_ : tmp_));
  fd_ = -1;
  if (error.empty() && !stream && std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    error = errno_message("cannot rename " + tmp_ + " to " + path_);
  }
  if (!error.empty()) {
    discard();
    return error;
  }
  tmp_.clear();  // renamed: nothing to remove
  if (!stream) {
    // Make the rename itself durable; failure here leaves a complete file, so it is not an error.
    const int dir = ::open(directory_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  }
  return "";
}

std::string write_file_atomically(const std::string& path, std::string_view bytes,
                                  const std::vector<std::string>& inputs) {
  AtomicFile::OpenResult opened = AtomicFile::create(path, inputs);
  if (!opened.ok()) return opened.error;
  opened.file->write(bytes);
  return opened.file->commit();
}

}  // namespace derail::files
