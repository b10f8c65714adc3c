#pragma once
// A candump log file opened for reading on a host, as a FrameStream's ByteSource: checked as
// io/files checks every input (a regular file of a plausible size that nobody else may change;
// what was opened is what was checked), read through stdio, and rewound for a second pass (a
// replay scans its log, then streams it). Never throws.
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>

#include "derail/candump/frame_stream.hpp"

namespace derail::candump {

class LogFile final : public ByteSource {
 public:
  struct OpenResult;
  static OpenResult open(const std::string& path);

  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;
  ~LogFile();

  std::ptrdiff_t read(char* out, std::size_t capacity) override;
  // Back to the first byte; false if the file cannot seek.
  bool rewind();
  const std::string& path() const { return path_; }

 private:
  LogFile(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}
  std::FILE* file_;
  std::string path_;
};

struct LogFile::OpenResult {
  std::unique_ptr<LogFile> file;  // null on failure
  std::string error;              // "cannot open <path>: <strerror>" or "refused <path>: <rule>"
  bool ok() const { return file != nullptr; }
};

}  // namespace derail::candump
