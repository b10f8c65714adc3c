#pragma once
// The test port of the image: the monitor's bus as two host files reached through semihosting, a
// candump log of input frames read in chunks (never loaded whole: the logs are up to a few MB, the
// RAM 256 KiB: log_port::StreamedLogSource) and a candump log of output frames written a buffer
// at a time, in virtual time, exactly as `derail replay` does it on Linux: the same line parser,
// clock rule and formatter (io/candump), the same source and sink rules (firmware/log_port). The only file of the image
// that calls the host.
#include <array>
#include <cstddef>
#include <cstdint>

#include "derail/candump/frame_stream.hpp"
#include "derail/candump/logged_frame.hpp"
#include "derail/log_port/log_port.hpp"
#include "derail/log_port/streamed_log.hpp"
#include "derail/m7/can_port.hpp"

namespace derail::m7 {

// A host file through semihosting: read as a candump::ByteSource, written as a TextOutput.
class HostFile final : public candump::ByteSource, public log_port::TextOutput {
 public:
  enum class Mode { read, write };
  HostFile() = default;
  HostFile(const HostFile&) = delete;
  HostFile& operator=(const HostFile&) = delete;
  ~HostFile() { close(); }

  bool open(const char* path, Mode mode);
  bool close();  // false if closing failed (a write may have been lost)
  bool is_open() const { return handle_ >= 0; }

  std::ptrdiff_t read(char* out, std::size_t capacity) override;
  bool write(const char* text, std::size_t size) override;
  // Reads the whole file into out[0, capacity): its size, or -1 if it does not fit or fails.
  long read_all(std::uint8_t* out, std::size_t capacity);

 private:
  int handle_ = -1;
};

// The CAN port of the tests: the input log in, the output log out.
class LogCanPort final : public CanPort {
 public:
  LogCanPort(log_port::StreamedLogSource& source, log_port::LogLineSink& sink) : source_(&source), sink_(&sink) {}
  std::size_t poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) override {
    return source_->poll(now_ns, max_frames, to);
  }
  bool degraded() const override { return source_->degraded(); }
  void send(const monitor::TickFrames& frames, const monitor::TickContext& tick) override { sink_->send(frames, tick); }
  std::uint64_t dropped() const override { return sink_->dropped(); }

 private:
  log_port::StreamedLogSource* source_;
  log_port::LogLineSink* sink_;
};

}  // namespace derail::m7
