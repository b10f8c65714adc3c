// BusReplayer: see bus_replayer.hpp.
#include "derail/hil/bus_replayer.hpp"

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
#include <vector>

#include <fmt/format.h>

#include "derail/clock/clocks.hpp"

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
  std::uint32_t index;     // frame index (can_frame, dds_sample) or action index
};

// Sets or clears IFF_UP: what `ip link set dev IFACE up/down` does, without a process start.
int set_interface_up(int fd, std::string_view iface, bool up) {
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, iface.data(), std::min(iface.size(), sizeof ifr.ifr_name - 1));
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0) return errno;
  if (up) ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP);
  else ifr.ifr_flags = static_cast<short>(ifr.ifr_flags & ~IFF_UP);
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
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.offset_ns < b.offset_ns; });
  std::vector<std::int64_t> event_offsets(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) event_offsets[i] = events[i].offset_ns;

  const std::size_t batch_max = std::max<std::size_t>(options.max_batch_frames, 1);
  std::vector<mmsghdr> msgs(batch_max);
  std::vector<iovec> iovs(batch_max);
  std::vector<std::int64_t> errors_ns;
  errors_ns.reserve(events.size());
  const int fd = socket_.fd();
  const auto fail = [&](std::string what) {
    ++report.timing.send_failures;
    if (report.first_error.empty()) report.first_error = std::move(what);
  };

  // Sends events [begin, end) that are all CAN frames, in sendmmsg batches.
  const auto send_frames = [&](std::size_t begin, std::size_t end) {
    std::size_t next = begin;
    int busy = 0;
    while (next < end) {
      const std::size_t count = std::min(end - next, batch_max);
      for (std::size_t m = 0; m < count; ++m) {
        iovs[m].iov_base = &linux_frames[events[next + m].index];
        iovs[m].iov_len = sizeof(can_frame);
        msgs[m] = mmsghdr{};
        msgs[m].msg_hdr.msg_iov = &iovs[m];
        msgs[m].msg_hdr.msg_iovlen = 1;
      }
      const int sent = sendmmsg(fd, msgs.data(), static_cast<unsigned>(count), MSG_DONTWAIT);
      const int e = errno;
      const std::int64_t now = now_ns(CLOCK_MONOTONIC);
      if (sent > 0) {
        for (int m = 0; m < sent; ++m) {
          errors_ns.push_back(now - (base.start_monotonic_ns + events[next + static_cast<std::size_t>(m)].offset_ns));
        }
        report.can_frames_sent += static_cast<std::uint64_t>(sent);
        next += static_cast<std::size_t>(sent);
        busy = 0;
        continue;
      }
      if ((e == EAGAIN || e == ENOBUFS) && busy < options.busy_retries) {
        ++busy;
        ++report.busy_retries;
        sleep_until_monotonic_ns(now + options.retry_pause_ns);
        continue;
      }
      // The frame at `next` cannot go (interface down, still busy, ...): counted, the rest go on.
      if (e == ENETDOWN) ++report.interface_down_failures;
      const candump::LoggedFrame& f = frames[events[next].index];
      fail(fmt::format("send of the frame logged at {}.{:09} (id 0x{:X}) on {}: {}", f.time_ns / 1'000'000'000,
                       f.time_ns % 1'000'000'000, f.id, socket_.interface_name(), std::strerror(e)));
      ++next;
      busy = 0;
    }
  };

  std::size_t i = 0;
  while (i < events.size()) {
    const std::int64_t due = base.start_monotonic_ns + events[i].offset_ns;
    std::int64_t now = now_ns(CLOCK_MONOTONIC);
    if (now < due) {
      sleep_until_monotonic_ns(due);
      now = now_ns(CLOCK_MONOTONIC);
    }
    const std::size_t end = std::max(due_end(event_offsets, i, now - base.start_monotonic_ns), i + 1);
    // In order: runs of CAN frames in batches, DDS samples and actions between them.
    while (i < end) {
      if (events[i].kind == EventKind::can_frame) {
        std::size_t run_end = i;
        while (run_end < end && events[run_end].kind == EventKind::can_frame) ++run_end;
        send_frames(i, run_end);
        i = run_end;
        continue;
      }
      const Event& ev = events[i];
      if (ev.kind == EventKind::dds_sample) {
        const std::int64_t scheduled = base.start_monotonic_ns + ev.offset_ns;
        if (options.dds->publish(ev.index, now_ns(CLOCK_MONOTONIC))) {
          errors_ns.push_back(now_ns(CLOCK_MONOTONIC) - scheduled);
          ++report.dds_samples_sent;
        } else {
          fail(fmt::format("DDS write of the sample of frame {} failed", ev.index));
        }
      } else {
        const bool up = actions[ev.index].kind == BusActionKind::iface_up;
        if (const int err = set_interface_up(fd, socket_.interface_name(), up); err == 0) {
          ++report.actions_done;
        } else {
          ++report.action_failures;
          if (report.first_error.empty()) {
            report.first_error = fmt::format("bus action: cannot set {} {} (SIOCSIFFLAGS): {}", socket_.interface_name(),
                                             up ? "up" : "down", std::strerror(err));
          }
        }
      }
      ++i;
    }
  }
  report.duration_ns = now_ns(CLOCK_MONOTONIC) - base.start_monotonic_ns;
  report.timing.frames_sent = report.can_frames_sent + report.dds_samples_sent;
  summarise_timing_errors(errors_ns, report.timing);
  return report;
}

}  // namespace derail::hil
