#pragma once
// The monitor on a recorded bus, the part every port shares (`derail replay` on Linux, the
// Cortex-M7 image through semihosting), so that they give the same bytes:
//  - LogFrameSource: the frames of a candump log in virtual time. At each tick, in log order, the
//    frames stamped at or before the tick, each with its logged time as its receive time (a frame
//    stamped later holds back the ones after it); error frames go into the controller state as a
//    live socket's would (can::ControllerMonitor: DS_Flags bit 6); frames the classic frame set
//    cannot carry (FD, remote, extended id) are counted and skipped. Where the frames come from (a
//    vector in memory, a file streamed in chunks) is the port's: peek() and pop().
//  - LogLineSink: each tick's output frames as candump lines stamped with the tick's virtual time
//    (microseconds, truncated, as `candump -l` writes), on the interface of the input log's first
//    frame; gathered in a caller's buffer and handed to a TextOutput a buffer at a time.
// Freestanding: no heap, no exceptions, no OS call.
#include <array>
#include <cstddef>
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/controller_state.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/candump/logged_frame.hpp"
#include "derail/monitor/frame_port.hpp"

namespace derail::log_port {

// Inline, so that it has no key function: ports built with RTTI (Linux) can derive from it
// although this library is built without.
class LogFrameSource : public monitor::FrameSource {
 public:
  std::size_t poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) final {
    std::size_t delivered = 0;
    for (const candump::LoggedFrame* f = peek(); f != nullptr && f->time_ns <= now_ns && delivered < max_frames;
         f = peek()) {
      if (f->kind == candump::FrameKind::error) {
        std::array<std::uint8_t, 8> data{};
        for (std::size_t i = 0; i < data.size(); ++i) data[i] = f->data[i];
        controller_.on_error_frame(f->id, data, f->len > 8 ? std::uint8_t{8} : f->len);
        ++error_frames_;
      } else if (const candump::CanFrameConversion c = candump::to_can_frame(*f); c.ok()) {
        to.receive(c.frame, f->time_ns);
        ++delivered;
      } else {
        ++unusable_;  // FD, remote or extended frames: not part of the classic frame set
      }
      pop();
    }
    return delivered;
  }
  bool degraded() const final { return controller_.degraded(); }

  // Frames the monitor's classic-CAN frame set cannot carry (FD, remote, extended id): counted.
  std::uint64_t unusable() const { return unusable_; }
  // Error frames (CAN_ERR_FLAG set in the logged id: `20000080#...` is one): counted, taken into
  // the controller state, never delivered.
  std::uint64_t error_frames() const { return error_frames_; }
  const can::ControllerMonitor& controller() const { return controller_; }

 protected:
  ~LogFrameSource() = default;
  // The log's next frame, not taken yet; null at the end.
  virtual const candump::LoggedFrame* peek() = 0;
  // Takes the frame peek() returned.
  virtual void pop() = 0;

 private:
  std::uint64_t unusable_ = 0;
  std::uint64_t error_frames_ = 0;
  can::ControllerMonitor controller_;
};

// Where a sink's text goes: a file, a string written whole at the end.
class TextOutput {
 public:
  // False when the text could not be written (the sink then counts its frames as dropped).
  virtual bool write(const char* text, std::size_t size) = 0;

 protected:
  ~TextOutput() = default;
};

class LogLineSink final : public monitor::FrameSink {
 public:
  // `buffer` holds at least candump::kMaxFormattedLineLength chars; it and `out` outlive the sink.
  LogLineSink(const candump::InterfaceName& iface, TextOutput& out, char* buffer, std::size_t capacity);

  void send(const monitor::TickFrames& frames, const monitor::TickContext& tick) override;
  // One frame stamped at time_ns outside any tick (the start-up fault frame).
  void write_frame(const can::CanFrame& frame, std::int64_t time_ns);
  // Hands what is buffered to the output; false if any write failed (now or before).
  bool flush();

  // Frames that could not be formatted or written.
  std::uint64_t dropped() const override { return dropped_; }
  std::uint64_t frames_written() const { return written_; }

 private:
  candump::InterfaceName iface_;
  TextOutput* out_;
  char* buffer_;
  std::size_t capacity_;
  std::size_t used_ = 0;
  std::uint64_t pending_frames_ = 0;  // in the buffer, not yet handed on
  std::uint64_t written_ = 0;
  std::uint64_t dropped_ = 0;
  bool failed_ = false;
};

}  // namespace derail::log_port
