#pragma once
// Any log the tools replay, opened by its extension: `.asc` (Vector ASC), `.blf` (Vector BLF),
// anything else a candump log. Each is read as candump text, the bytes candump::FrameStream parses,
// so every replay keeps its one stream, its clock rule (frame_stream.hpp) and its words for a
// bad line: an ASC file's lines that are not frames become blank lines (line N of the stream is
// line N of the file); a BLF file's frames are lines 1, 2, ... A fault of the file's own format
// ends the read (read() < 0) with error() saying where: "line 12: ..." or "byte 4096: ...".
// Streams: one line (or one BLF container) at a time, rewindable for a second pass.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "derail/candump/frame_stream.hpp"

namespace derail::vector_log {

enum class LogFormat : std::uint8_t { candump, asc, blf };

// By the extension, in either case: .asc, .blf, else candump.
LogFormat log_format_of(std::string_view path);
std::string_view to_string(LogFormat format);  // "candump", "ASC", "BLF"

class LogInput : public candump::ByteSource {
 public:
  LogInput() = default;
  LogInput(const LogInput&) = delete;
  LogInput& operator=(const LogInput&) = delete;
  virtual ~LogInput() = default;
  // Back to the first byte; false if that fails.
  virtual bool rewind() = 0;
  // After read() < 0: where in the file and why; "" when the system's read failed (errno).
  virtual const std::string& error() const = 0;
  virtual LogFormat format() const = 0;
};

struct OpenedLog {
  std::unique_ptr<LogInput> log;  // null on failure
  std::string error;              // "cannot open <path>: ...", "refused ...", or "byte N: ..." (a BLF header)
  bool ok() const { return log != nullptr; }
};

OpenedLog open_log(const std::string& path);

}  // namespace derail::vector_log
