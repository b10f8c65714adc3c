// BusReplayer: see bus_replayer.hpp.
#include "derail/hil/bus_replayer.hpp"

#include "derail/log_port/scan_words.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "derail/clocks/clocks.hpp"

namespace derail::hil {
namespace {

using clocks::now_ns;
using clocks::sleep_until_monotonic_ns;

can_frame to_linux_frame(const candump::LoggedFrame& f) {
  can_frame cf{};
  cf.can_id = candump::socketcan_id(f);
  cf.len = std::min<std::uint8_t>(f.len, CAN_MAX_DLEN);
  if (f.kind != candump::FrameKind::remote) std::memcpy(cf.data, f.data.data(), cf.len);
  if (f.raw_dlc > CAN_MAX_DLEN && cf.len == CAN_MAX_DLEN) cf.len8_dlc = f.raw_dlc;
  return cf;
}

enum class EventKind : std::uint8_t { can_frame, dds_sample, bus_action };

struct Event {
  std::int64_t offset_ns;  // from the start instant
  EventKind kind;
  std::uint32_t index;  // frame index (can_frame, dds_sample) or action index
};

// Sets or clears IFF_UP: what `ip link set dev IFACE up/down` does, without a process start.
int set_interface_up(int fd, std::string_view iface, bool up) {
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, iface.data(), std::min(iface.size(), sizeof ifr.ifr_name - 1));
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0) return errno;
  if (up)
    ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP);
  else
    ifr.ifr_flags = static_cast<short>(ifr.ifr_flags & ~IFF_UP);
  if (ioctl(fd, SIOCSIFFLAGS, &ifr) != 0) return errno;
  return 0;
}

}  // namespace

ReplayTimeBase time_base_starting_in(std::int64_t lead_ns, std::int64_t log_t0_ns) {
  // The realtime read bracketed by two monotonic reads; the tightest of a few tries is kept,
  // because a read can be preempted (inside user-mode Linux each clock read is a syscall:
  // one bad pairing put received frames 0.2-0.4 ms before they were sent).
  std::int64_t best_gap = INT64_MAX, mono = 0, real = 0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::int64_t before = now_ns(CLOCK_MONOTONIC);
    const std::int64_t r = now_ns(CLOCK_REALTIME);
    const std::int64_t after = now_ns(CLOCK_MONOTONIC);
    if (after - before < best_gap) {
      best_gap = after - before;
      mono = before + (after - before) / 2;
      real = r;
    }
  }
  return time_base_from(mono, real, lead_ns, log_t0_ns);
}

// The default transmitter: the replayer's CAN_RAW socket, one sendmmsg per batch.
class BusReplayer::SocketTransmitter final : public CanTransmitter {
 public:
  explicit SocketTransmitter(socketcan::CanSocket& socket) : socket_(&socket) {}
  void reserve(std::size_t batch) {
    if (msgs_.size() < batch) {
      msgs_.resize(batch);
      iovs_.resize(batch);
    }
  }
  int send(const can_frame* const* frames, const std::int64_t* /*due*/, std::size_t count) override {
    reserve(count);
    for (std::size_t m = 0; m < count; ++m) {
      iovs_[m].iov_base = const_cast<can_frame*>(frames[m]);
      iovs_[m].iov_len = sizeof(can_frame);
      msgs_[m] = mmsghdr{};
      msgs_[m].msg_hdr.msg_iov = &iovs_[m];
      msgs_[m].msg_hdr.msg_iovlen = 1;
    }
    return sendmmsg(socket_->fd(), msgs_.data(), static_cast<unsigned>(count), MSG_DONTWAIT);
  }
  int set_up(bool up) override { return set_interface_up(socket_->fd(), socket_->interface_name(), up); }

 private:
  socketcan::CanSocket* socket_;
  std::vector<mmsghdr> msgs_;
  std::vector<iovec> iovs_;
};

namespace {

// The send loop over a window of events in time order, shared by the whole and the streamed
// replay: sleeps to each wake-up, sends every frame due by then in batches, runs DDS samples and
// bus actions between them; the timing errors go to a fixed histogram.
class ReplayRun {
 public:
  ReplayRun(CanTransmitter& tx, std::string_view iface, const ReplayTimeBase& base, const ReplayOptions& options,
            ReplayReport& report)
      : tx_(&tx),
        iface_(iface),
        base_(base),
        options_(options),
        report_(&report),
        batch_max_(std::max<std::size_t>(options.max_batch_frames, 1)),
        batch_(batch_max_),
        dues_(batch_max_),
        histogram_(std::make_unique<TimingHistogram>()) {}

  // Plays events[begin, end of events) in order (frames and linux_frames indexed by
  // Event::index, actions likewise). Returns the index reached: the end, or earlier once no more
  // than `low_water` events are left (the caller then reads more).
  std::size_t play(std::span<const Event> events, std::span<const candump::LoggedFrame> frames,
                   std::span<const can_frame> linux_frames, std::span<const BusAction> actions, std::size_t begin,
                   std::size_t low_water) {
    std::size_t i = begin;
    while (i < events.size()) {
      if (events.size() - i <= low_water) return i;
      const std::int64_t due = base_.start_monotonic_ns + events[i].offset_ns;
      std::int64_t now = now_ns(CLOCK_MONOTONIC);
      if (now < due) {
        sleep_until_monotonic_ns(due);
        now = now_ns(CLOCK_MONOTONIC);
      }
      // Every event due at this wake-up (at least the one woken for).
      std::size_t end = i + 1;
      while (end < events.size() && events[end].offset_ns <= now - base_.start_monotonic_ns) ++end;
      // In order: runs of CAN frames in batches, DDS samples and actions between them.
      while (i < end) {
        if (events[i].kind == EventKind::can_frame) {
          std::size_t run_end = i;
          while (run_end < end && events[run_end].kind == EventKind::can_frame) ++run_end;
          send_frames(events, frames, linux_frames, i, run_end);
          i = run_end;
          continue;
        }
        const Event& ev = events[i];
        if (ev.kind == EventKind::dds_sample) {
          const std::int64_t scheduled = base_.start_monotonic_ns + ev.offset_ns;
          if (options_.dds->publish(ev.index, now_ns(CLOCK_MONOTONIC))) {
            histogram_->add(now_ns(CLOCK_MONOTONIC) - scheduled);
            ++report_->dds_samples_sent;
          } else {
            fail(fmt::format("DDS write of the sample of frame {} failed", ev.index));
          }
        } else {
          const bool up = actions[ev.index].kind == BusActionKind::iface_up;
          if (const int err = tx_->set_up(up); err == 0) {
            ++report_->actions_done;
          } else {
            ++report_->action_failures;
            if (report_->first_error.empty()) {
              report_->first_error = fmt::format("bus action: cannot set {} {} (SIOCSIFFLAGS): {}", iface_,
                                                 up ? "up" : "down", std::strerror(err));
            }
          }
        }
        ++i;
      }
    }
    return i;
  }

  void finish() {
    report_->duration_ns = now_ns(CLOCK_MONOTONIC) - base_.start_monotonic_ns;
    report_->timing.frames_sent = report_->can_frames_sent + report_->dds_samples_sent;
    histogram_->summarise(report_->timing);
  }

 private:
  void fail(std::string what) {
    ++report_->timing.send_failures;
    if (report_->first_error.empty()) report_->first_error = std::move(what);
  }

  // Sends events [begin, end), all CAN frames, in batches.
  void send_frames(std::span<const Event> events, std::span<const candump::LoggedFrame> frames,
                   std::span<const can_frame> linux_frames, std::size_t begin, std::size_t end) {
    std::size_t next = begin;
    int busy = 0;
    while (next < end) {
      const std::size_t count = std::min(end - next, batch_max_);
      for (std::size_t m = 0; m < count; ++m) {
        batch_[m] = &linux_frames[events[next + m].index];
        dues_[m] = base_.start_monotonic_ns + events[next + m].offset_ns;
      }
      const int sent = tx_->send(batch_.data(), dues_.data(), count);
      const int e = errno;
      const std::int64_t now = now_ns(CLOCK_MONOTONIC);
      if (sent > 0) {
        for (int m = 0; m < sent; ++m) histogram_->add(now - dues_[static_cast<std::size_t>(m)]);
        report_->can_frames_sent += static_cast<std::uint64_t>(sent);
        next += static_cast<std::size_t>(sent);
        busy = 0;
        continue;
      }
      if ((e == EAGAIN || e == ENOBUFS) && busy < options_.busy_retries) {
        ++busy;
        ++report_->busy_retries;
        sleep_until_monotonic_ns(now + options_.retry_pause_ns);
        continue;
      }
      // The frame at `next` cannot go (interface down, still busy, ...): counted, the rest go on.
      if (e == ENETDOWN) ++report_->interface_down_failures;
      const candump::LoggedFrame& f = frames[events[next].index];
      fail(fmt::format("send of the frame logged at {}.{:09} (id 0x{:X}) on {}: {}", f.time_ns / 1'000'000'000,
                       f.time_ns % 1'000'000'000, f.id, iface_, std::strerror(e)));
      ++next;
      busy = 0;
    }
  }

  CanTransmitter* tx_;
  std::string iface_;
  ReplayTimeBase base_;
  ReplayOptions options_;
  ReplayReport* report_;
  std::size_t batch_max_;
  std::vector<const can_frame*> batch_;
  std::vector<std::int64_t> dues_;
  std::unique_ptr<TimingHistogram> histogram_;
};

constexpr std::size_t kLogReadBufferSize = 64 * 1024;

}  // namespace

BusReplayer::BusReplayer() : socket_transmitter_(std::make_unique<SocketTransmitter>(socket_)) {}
BusReplayer::~BusReplayer() = default;

CanTransmitter& BusReplayer::transmitter() { return transmitter_ != nullptr ? *transmitter_ : *socket_transmitter_; }

socketcan::Error BusReplayer::open(std::string_view iface) {
  socketcan::Error e = socket_.open(iface, {});
  if (!e.ok()) return e;
  // A sender only: no error frames piling up in a queue nobody reads.
  const can_err_mask_t none = 0;
  (void)setsockopt(socket_.fd(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &none, sizeof none);
  return e;
}

ReplayReport BusReplayer::replay(std::span<const candump::LoggedFrame> frames, std::span<const BusAction> actions,
                                 const ReplayTimeBase& base, const ReplayOptions& options) {
  ReplayReport report;
  report.time_base = base;
  if (frames.empty() && actions.empty()) return report;
  const std::size_t loops = std::max<std::size_t>(options.loops, 1);
  const std::int64_t t0 = base.log_t0_ns;

  // The plan: every event with its offset from the start, in time order (stable: log order).
  std::vector<std::int64_t> log_times(frames.size());
  std::vector<std::int64_t> offsets(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) log_times[k] = frames[k].time_ns;
  schedule_offsets_ns(log_times, offsets);
  const std::int64_t first_offset = frames.empty() ? 0 : frames.front().time_ns - t0;
  std::vector<Event> events;
  events.reserve(frames.size() * loops + actions.size());
  std::vector<can_frame> linux_frames(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) linux_frames[k] = to_linux_frame(frames[k]);
  // Actions first: at equal times an action applies to the frames logged with it (a frame at
  // the instant of iface_down is not delivered, one at the instant of iface_up is).
  for (std::size_t a = 0; a < actions.size(); ++a) {
    events.push_back({actions[a].time_ns - t0, EventKind::bus_action, static_cast<std::uint32_t>(a)});
  }
  for (std::size_t loop = 0; loop < loops; ++loop) {
    const std::int64_t loop_offset =
        frames.empty() ? 0 : loop_start_offset_ns(frames.front().time_ns, frames.back().time_ns, frames.size(), loop);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const auto index = static_cast<std::uint32_t>(k);
      const std::int64_t at = first_offset + loop_offset + offsets[k];
      if (frames[k].fd) {
        ++report.skipped_fd_frames;
        continue;
      }
      const FrameRoute route = options.dds != nullptr ? options.dds->route(k) : FrameRoute::can;
      if (route == FrameRoute::drop) {
        ++report.dropped_frames;
        continue;
      }
      events.push_back({at, route == FrameRoute::dds ? EventKind::dds_sample : EventKind::can_frame, index});
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.offset_ns < b.offset_ns; });

  if (transmitter_ == nullptr) socket_transmitter_->reserve(std::max<std::size_t>(options.max_batch_frames, 1));
  ReplayRun run(transmitter(), socket_.interface_name(), base, options, report);
  run.play(events, frames, linux_frames, actions, 0, 0);
  run.finish();
  return report;
}

ReplayReport BusReplayer::replay(FrameBlockSource& source, const LogSpan& span, const ReplayTimeBase& base,
                                 const ReplayOptions& options) {
  ReplayReport report;
  report.time_base = base;
  if (span.frames == 0) return report;
  const std::size_t loops = std::max<std::size_t>(options.loops, 1);
  const std::size_t block = std::max<std::size_t>(options.block_frames, 2);
  const std::size_t low_water = block / 2;
  // The window: the frames read and not yet sent, each with its event (Event::index = its slot).
  std::vector<candump::LoggedFrame> frames(block);
  std::vector<can_frame> linux_frames(block);
  std::vector<Event> events(block);
  ReplayOptions po = options;
  po.dds = nullptr;  // DDS routes are by frame index over a whole log
  if (transmitter_ == nullptr) socket_transmitter_->reserve(std::max<std::size_t>(options.max_batch_frames, 1));
  ReplayRun run(transmitter(), socket_.interface_name(), base, po, report);
  const std::int64_t first_offset = span.first_ns - base.log_t0_ns;

  for (std::size_t loop = 0; loop < loops; ++loop) {
    if (loop > 0 && !source.rewind()) break;
    const std::int64_t loop_offset =
        loop_start_offset_ns(span.first_ns, span.last_ns, static_cast<std::size_t>(span.frames), loop);
    std::int64_t last_offset = 0;  // the schedule never goes back (schedule_offsets_ns)
    std::size_t n = 0;             // events in the window
    bool ended = false;
    for (;;) {
      if (!ended && n <= low_water) {
        const std::size_t got = source.read_block(std::span(frames).subspan(n, block - n));
        if (got == 0) ended = true;
        std::size_t kept = n;
        for (std::size_t j = n; j < n + got; ++j) {
          const candump::LoggedFrame& f = frames[j];
          last_offset = std::max(last_offset, f.time_ns - span.first_ns);
          if (f.fd) {
            ++report.skipped_fd_frames;
            continue;
          }
          if (kept != j) frames[kept] = f;
          linux_frames[kept] = to_linux_frame(frames[kept]);
          events[kept] = {first_offset + loop_offset + last_offset, EventKind::can_frame,
                          static_cast<std::uint32_t>(kept)};
          ++kept;
        }
        n = kept;
      }
      if (n == 0) {
        if (ended) break;
        continue;
      }
      const std::size_t reached =
          run.play(std::span<const Event>(events.data(), n), frames, linux_frames, {}, 0, ended ? 0 : low_water);
      // What is left moves to the front of the window.
      for (std::size_t j = reached; j < n; ++j) {
        events[j - reached] = events[j];
        events[j - reached].index = static_cast<std::uint32_t>(j - reached);
        frames[j - reached] = frames[j];
        linux_frames[j - reached] = linux_frames[j];
      }
      n -= reached;
      if (ended && n == 0) break;
    }
  }
  run.finish();
  return report;
}

LogBlockSource::LogBlockSource(std::unique_ptr<vector_log::LogInput> file, std::string path,
                               const candump::ReadOptions& options)
    : file_(std::move(file)),
      path_(std::move(path)),
      buffer_(new char[kLogReadBufferSize]),
      stream_(std::make_unique<candump::FrameStream>(*file_, buffer_.get(), kLogReadBufferSize, options)),
      options_(options) {}

LogBlockSource::OpenResult LogBlockSource::open(const std::string& path, const candump::ReadOptions& options) {
  OpenResult r;
  vector_log::OpenedLog opened = vector_log::open_log(path);
  if (!opened.ok()) {
    r.error = std::move(opened.error);
    return r;
  }
  r.source.reset(new LogBlockSource(std::move(opened.log), path, options));
  return r;
}

bool LogBlockSource::scan(LogSpan& span) {
  // The replays' one first pass (log_port::scan_log), through this source's file and buffer.
  span = log_port::scan_log(*file_, buffer_.get(), kLogReadBufferSize, options_);
  if (!span.ok()) {
    const bool own = span.status == log_port::LogScan::Status::read_error && !file_->error().empty();
    error_ = own ? file_->error() : log_port::scan_error_words(span);
    ended_ = true;
    return false;
  }
  return rewind();
}

std::size_t LogBlockSource::read_block(std::span<candump::LoggedFrame> out) {
  std::size_t n = 0;
  while (!ended_ && n < out.size()) {
    const candump::StreamStep s = stream_->next();
    switch (s.status) {
      case candump::StreamStatus::frame: out[n++] = s.frame; break;
      case candump::StreamStatus::line_error:
        error_ = fmt::format("line {}: {}", s.line, candump::to_string(s.error));
        ended_ = true;
        break;
      case candump::StreamStatus::io_error:
        error_ = !file_->error().empty() ? file_->error()
                                         : fmt::format("read error after line {}: {}", s.line, std::strerror(errno));
        ended_ = true;
        break;
      case candump::StreamStatus::end: ended_ = true; break;
    }
  }
  frames_read_ += n;
  return n;
}

bool LogBlockSource::rewind() {
  if (!file_->rewind()) {
    if (error_.empty()) error_ = fmt::format("cannot read it a second time: {}", std::strerror(errno));
    ended_ = true;
    return false;
  }
  // The clock rule starts afresh: every pass sees the same times.
  *stream_ = candump::FrameStream(*file_, buffer_.get(), kLogReadBufferSize, options_);
  ended_ = !error_.empty();
  return error_.empty();
}

}  // namespace derail::hil
