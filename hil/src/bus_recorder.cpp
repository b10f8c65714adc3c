// BusRecorder: see bus_recorder.hpp.
#include "derail/hil/bus_recorder.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <poll.h>
#include <sys/socket.h>

#include <array>
#include <cstring>
#include <utility>

#include "derail/candump/line_format.hpp"
#include "derail/vector_log/log_input.hpp"

namespace derail::hil {

candump::LoggedFrame to_logged_frame(const socketcan::RawFrame& frame, const ReplayTimeBase& base,
                                     const candump::InterfaceName& log_iface) {
  candump::LoggedFrame f;
  f.time_ns = to_log_time_ns(frame.rx_time_ns, base);
  f.iface = log_iface;
  f.len = std::min<std::uint8_t>(frame.dlc, candump::kMaxClassicDataLength);
  if (frame.error_frame) {
    f.kind = candump::FrameKind::error;
    f.id = frame.id & candump::kMaxExtendedId;
  } else {
    f.extended = (frame.id & socketcan::kExtendedIdFlag) != 0U;
    f.id = frame.id & (f.extended ? socketcan::kExtendedIdMask : socketcan::kStandardIdMask);
    f.kind = (frame.id & socketcan::kRemoteFlag) != 0U ? candump::FrameKind::remote : candump::FrameKind::data;
  }
  if (f.kind != candump::FrameKind::remote) std::memcpy(f.data.data(), frame.data.data(), f.len);
  return f;
}

std::vector<candump::LoggedFrame> recorded_frames(std::span<const socketcan::RawFrame> raw, const ReplayTimeBase& base,
                                                  const candump::InterfaceName& log_iface, std::uint64_t* left_out) {
  std::vector<candump::LoggedFrame> out;
  out.reserve(raw.size());
  std::uint64_t negative = 0;
  for (const socketcan::RawFrame& r : raw) {
    candump::LoggedFrame f = to_logged_frame(r, base, log_iface);
    if (f.time_ns < 0) {
      ++negative;
      continue;
    }
    out.push_back(f);
  }
  if (left_out != nullptr) *left_out = negative;
  return out;
}

RecordWriter::RecordWriter(std::unique_ptr<files::AtomicFile> file, const ReplayTimeBase& base,
                           const candump::InterfaceName& iface)
    : file_(std::move(file)), base_(base), iface_(iface) {
  pending_.reserve(kBlockFrames * candump::kMaxFormattedLineLength);
  if (vector_log::log_format_of(file_->path()) == vector_log::LogFormat::asc) {
    asc_ = std::make_unique<vector_log::CandumpToAsc>(
        [](void* f, std::string_view text) { return static_cast<files::AtomicFile*>(f)->write(text); }, file_.get());
  }
}

RecordWriter::~RecordWriter() = default;

RecordWriter::OpenResult RecordWriter::create(const std::string& path, const ReplayTimeBase& base,
                                              const candump::InterfaceName& log_iface,
                                              const std::vector<std::string>& inputs) {
  OpenResult r;
  files::AtomicFile::OpenResult opened = files::AtomicFile::create(path, inputs);
  if (!opened.ok()) {
    r.error = std::move(opened.error);
    return r;
  }
  r.writer.reset(new RecordWriter(std::move(opened.file), base, log_iface));
  return r;
}

void RecordWriter::take(std::span<const socketcan::RawFrame> frames) {
  for (const socketcan::RawFrame& raw : frames) {
    const candump::LoggedFrame f = to_logged_frame(raw, base_, iface_);
    if (f.time_ns < 0) {
      ++left_out_;
      continue;
    }
    const candump::FrameError e = candump::append_line(f, candump::TimestampPrecision::microseconds, pending_);
    if (e != candump::FrameError::none) {
      if (error_.empty())
        error_ = file_->path() + ": frame " + std::to_string(frames_ + 1) + ": " + std::string(to_string(e));
      continue;
    }
    ++frames_;
    if (++pending_frames_ >= kBlockFrames) write_pending();
  }
}

void RecordWriter::write_pending() {
  // A failure is kept: commit() reports it.
  if (!pending_.empty() && asc_ != nullptr && !asc_->write(pending_) && error_.empty()) {
    error_ = file_->path() + ": " + asc_->error();
  }
  if (!pending_.empty() && asc_ == nullptr) (void)file_->write(pending_);
  pending_.clear();
  pending_frames_ = 0;
}

std::string RecordWriter::commit() {
  write_pending();
  if (asc_ != nullptr && !asc_->finish() && error_.empty()) error_ = file_->path() + ": " + asc_->error();
  if (!error_.empty()) return error_;  // the temporary goes with the writer
  return file_->commit();
}

socketcan::Error BusRecorder::start(const RecorderOptions& options, RecordedFrameSink* sink) {
  stop();
  socketcan::Options so;
  so.accept_all_ids = true;
  so.receive_buffer_bytes = options.receive_buffer_bytes;
  socketcan::Error e = socket_.open(options.iface, {}, so);
  if (!e.ok()) return e;
  // Kernel-side filters: CanSocket's ID list is short; the output range is one mask.
  const int fd = socket_.fd();
  if (!options.all_frames) {
    can_filter outputs{};
    outputs.can_id = kMonitorOutputIdFirst;
    outputs.can_mask = CAN_EFF_FLAG | CAN_RTR_FLAG | (CAN_SFF_MASK & ~(kMonitorOutputIdLast - kMonitorOutputIdFirst));
    const can_err_mask_t no_errors = 0;
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &outputs, sizeof outputs) != 0 ||
        setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &no_errors, sizeof no_errors) != 0) {
      e = {socketcan::Status::io_error, errno, "setsockopt(CAN_RAW_FILTER 0x200..0x2FF)"};
      socket_.close();
      return e;
    }
  } else {
    const can_err_mask_t every_error = CAN_ERR_MASK;
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &every_error, sizeof every_error) != 0) {
      e = {socketcan::Status::io_error, errno, "setsockopt(CAN_RAW_ERR_FILTER all)"};
      socket_.close();
      return e;
    }
  }
  raw_.clear();
  sink_ = sink;
  if (sink_ == nullptr) raw_.reserve(options.reserve_frames);
  taken_ = 0;
  counts_ = {};
  thread_ = std::jthread([this](const std::stop_token& stop) { run(stop); });
  return e;
}

void BusRecorder::run(const std::stop_token& stop) {
  std::array<socketcan::RawFrame, 256> buf{};
  pollfd p{socket_.fd(), POLLIN, 0};
  for (;;) {
    const bool stopping = stop.stop_requested();
    // Short poll timeout: stop() is seen within 20 ms; the final pass drains what is queued.
    if (!stopping) (void)poll(&p, 1, 20);
    for (;;) {
      const socketcan::DrainResult d = socket_.drain(buf);
      for (std::size_t k = 0; k < d.count; ++k) {
        if (sink_ == nullptr) raw_.push_back(buf[k]);
        if (buf[k].error_frame) ++counts_.error_frames;
      }
      if (sink_ != nullptr && d.count > 0) {
        sink_->take(std::span<const socketcan::RawFrame>(buf.data(), d.count));
        taken_ += d.count;
      }
      if (d.count < buf.size()) break;
    }
    if (stopping) break;
  }
}

void BusRecorder::stop() {
  if (!thread_.joinable()) return;
  thread_.request_stop();
  thread_.join();
  counts_.frames = sink_ != nullptr ? taken_ : raw_.size();
  counts_.queue_drops = socket_.stats().rx_queue_drops;
  counts_.receive_errors = socket_.stats().rx_errors + socket_.stats().rx_malformed;
  socket_.close();
}

std::vector<candump::LoggedFrame> BusRecorder::frames(const ReplayTimeBase& base,
                                                      const candump::InterfaceName& log_iface,
                                                      std::uint64_t* left_out) const {
  return recorded_frames(raw_, base, log_iface, left_out);
}

RecorderCounts BusRecorder::counts() const { return counts_; }

}  // namespace derail::hil
