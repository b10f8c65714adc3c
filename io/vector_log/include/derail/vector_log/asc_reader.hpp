#pragma once
// An ASC log file read line by line (asc_parser.hpp): checked and opened as every input log
// (candump::LogFile), read through a fixed buffer, so memory does not depend on the file's length.
// The first bad line ends the read: "line 12: identifier out of range ...". Never throws.
#include <cstddef>
#include <memory>
#include <string>

#include "derail/candump/log_file.hpp"
#include "derail/vector_log/asc_parser.hpp"
#include "derail/vector_log/frame_step.hpp"

namespace derail::vector_log {

class AscReader {
 public:
  struct OpenResult;
  static OpenResult open(const std::string& path);

  // The next frame; header, blank and event lines are passed over.
  FrameStep next();
  // Back to the first line (a replay reads its log twice); false if the file cannot seek.
  bool rewind();

  std::size_t lines_read() const { return line_number_; }
  std::size_t events_passed_over() const { return events_; }

 private:
  explicit AscReader(std::unique_ptr<candump::LogFile> file);
  // The next line into line_; false at the end (io_failed set on a read error).
  bool read_line(bool& io_failed);

  std::unique_ptr<candump::LogFile> file_;
  std::unique_ptr<char[]> buffer_;
  std::size_t pos_ = 0, end_ = 0;
  std::string line_;
  bool failed_ = false;  // an error was returned: the read is over
  AscParser parser_;
  std::size_t line_number_ = 0;
  std::size_t events_ = 0;
};

struct AscReader::OpenResult {
  std::unique_ptr<AscReader> reader;  // null on failure
  std::string error;                  // "cannot open <path>: ..." or "refused <path>: ..."
  bool ok() const { return reader != nullptr; }
};

}  // namespace derail::vector_log
