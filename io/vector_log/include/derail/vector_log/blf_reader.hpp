#pragma once
// Vector's binary logging format (BLF) read container by container, as CANalyzer/CANoe and
// python-can's BLFWriter write it: a file header ("LOGG", its size, the measurement's start as a
// local SYSTEMTIME), then objects ("LOBJ": header size and version, object size, type), each
// followed by object-size % 4 bytes of padding. LOG_CONTAINER objects (type 10) hold further
// objects, stored or zlib-compressed (inflated with zlib); an object may continue in the next
// container. Read from them: CAN_MESSAGE (1) and CAN_MESSAGE2 (86) as classic data or remote
// frames, CAN_ERROR_EXT (73) as error frames; every other object (CAN FD, markers, statistics) is
// passed over and counted. Times: the object's stamp in 10 µs (flag 1) or 1 ns (flag 2) units
// after the file's start; channel N is interface `can<N-1>` (python-can's numbering).
// Memory: one container and the part of an object left from the one before, whatever the file's
// length (containers and objects over 64 MiB are refused). The first fault ends the read with
// its byte offset in the file: "byte 144: ...". Never throws.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "derail/candump/log_file.hpp"
#include "derail/vector_log/frame_step.hpp"

namespace derail::vector_log {

struct BlfOptions {
  // Times rounded to the microsecond, the resolution of the monitor's logs: a writer that stamps
  // objects from a floating-point difference (python-can) lands a few hundred ns off the
  // microsecond it meant.
  bool round_to_microseconds = true;
};

class BlfReader {
 public:
  struct OpenResult;
  static OpenResult open(const std::string& path, const BlfOptions& options = {});

  FrameStep next();
  bool rewind();  // back to the first object; false if the file cannot seek or its header fails
  std::uint64_t objects_passed_over() const { return passed_over_; }

 private:
  BlfReader(std::unique_ptr<candump::LogFile> file, const BlfOptions& options);
  std::size_t read_bytes(unsigned char* out, std::size_t n);
  std::string read_file_header();
  // Appends the next top-level object's content to data_: false at the end or on error_.
  bool load_more();
  std::string load_container(std::uint64_t at, std::uint32_t size);
  // The object at pos_: 1 a frame into `step`, 0 passed over, -1 more data needed, -2 error_.
  int take_object(FrameStep& step);
  std::string where(std::size_t pos) const;

  std::unique_ptr<candump::LogFile> file_;
  BlfOptions options_;
  std::uint64_t offset_ = 0;          // bytes of the file read
  std::uint64_t container_at_ = 0;    // file offset of the object data_ was last filled from
  std::uint64_t container_base_ = 0;  // uncompressed offset of data_[0] within that fill
  std::vector<unsigned char> data_;   // objects not yet taken
  std::vector<unsigned char> compressed_;
  std::size_t pos_ = 0;
  std::int64_t start_ns_ = 0;
  std::uint64_t passed_over_ = 0;
  bool ended_ = false;
  std::string error_;
};

struct BlfReader::OpenResult {
  std::unique_ptr<BlfReader> reader;  // null on failure
  std::string error;                  // "cannot open <path>: ...", or "byte N: ..." for the header
  bool ok() const { return reader != nullptr; }
};

}  // namespace derail::vector_log
