// BusRecorder: see bus_recorder.hpp.
#include "derail/hil/bus_recorder.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <poll.h>
#include <sys/socket.h>

#include <array>
#include <cstring>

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

BusRecorder::~BusRecorder() { stop(); }

socketcan::Error BusRecorder::start(const RecorderOptions& options) {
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
  raw_.reserve(options.reserve_frames);
  counts_ = {};
  stop_requested_.store(false);
  thread_ = std::thread([this] { run(); });
  return e;
}

void BusRecorder::run() {
  std::array<socketcan::RawFrame, 256> buf{};
  pollfd p{socket_.fd(), POLLIN, 0};
  for (;;) {
    const bool stopping = stop_requested_.load();
    // Short poll timeout: stop() is seen within 20 ms; the final pass drains what is queued.
    if (!stopping) (void)poll(&p, 1, 20);
    for (;;) {
      const socketcan::DrainResult d = socket_.drain(buf);
      for (std::size_t k = 0; k < d.count; ++k) {
        raw_.push_back(buf[k]);
        if (buf[k].error_frame) ++counts_.error_frames;
      }
      if (d.count < buf.size()) break;
    }
    if (stopping) break;
  }
}

void BusRecorder::stop() {
  if (!thread_.joinable()) return;
  stop_requested_.store(true);
  thread_.join();
  counts_.frames = raw_.size();
  counts_.queue_drops = socket_.stats().rx_queue_drops;
  counts_.receive_errors = socket_.stats().rx_errors + socket_.stats().rx_malformed;
  socket_.close();
}

std::vector<candump::LoggedFrame> BusRecorder::frames(const ReplayTimeBase& base, const candump::InterfaceName& log_iface,
                                                      std::uint64_t* left_out) const {
  std::vector<candump::LoggedFrame> out;
  out.reserve(raw_.size());
  std::uint64_t negative = 0;
  for (const socketcan::RawFrame& r : raw_) {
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

RecorderCounts BusRecorder::counts() const { return counts_; }

}  // namespace derail::hil
