// run_replay_command: see replay_command.hpp.
#include "derail/hil/replay_command.hpp"

#include <time.h>

#include <cerrno>

#include <fmt/format.h>

#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "derail/clock/clocks.hpp"
#include "derail/hil/bus_recorder.hpp"
#include "derail/hil/bus_replayer.hpp"

namespace derail::hil {
namespace {

using clocks::sleep_until_monotonic_ns;

}  // namespace

int run_replay_command(const ReplayCommandOptions& o, std::FILE* out, std::FILE* err) {
  const candump::LoadedLog log = candump::load_log(o.input_log);
  if (!log.ok()) {
    fmt::print(err, "derail-hil replay: {}: {}\n", o.input_log, log.first_error());
    return 2;
  }
  if (log.frames.empty()) {
    fmt::print(err, "derail-hil replay: {}: no frames in the log\n", o.input_log);
    return 2;
  }
  if (o.loops == 0) {
    fmt::print(err, "derail-hil replay: --loop wants at least 1\n");
    return 2;
  }
  BusReplayer replayer;
  if (const socketcan::Error e = replayer.open(o.iface); !e.ok()) {
    fmt::print(err, "derail-hil replay: --iface {}: {}\n", o.iface, e.message());
    return 1;
  }
  BusRecorder recorder;
  if (!o.record_log.empty()) {
    RecorderOptions ro;
    ro.iface = o.iface;
    ro.all_frames = o.record_all;
    if (const socketcan::Error e = recorder.start(ro); !e.ok()) {
      fmt::print(err, "derail-hil replay: --record on {}: {}\n", o.iface, e.message());
      return 1;
    }
  }
  const std::int64_t t0 = log.frames.front().time_ns;
  const ReplayTimeBase base = time_base_starting_in(static_cast<std::int64_t>(o.lead_s * 1e9), t0);
  ReplayOptions po;
  po.loops = o.loops;
  const ReplayReport rep = replayer.replay(log.frames, {}, base, po);
  const ReplayTiming& t = rep.timing;
  fmt::print(out,
             "derail-hil replay: {} frames x {} onto {} in {:.3f} s: {} sent, {} send failures, {} busy retries, "
             "{} CAN FD skipped\n"
             "timing error (send - scheduled): p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us\n",
             log.frames.size(), o.loops, o.iface, static_cast<double>(rep.duration_ns) * 1e-9, t.frames_sent,
             t.send_failures, rep.busy_retries, rep.skipped_fd_frames, t.p50_us, t.p99_us, t.max_us);
  if (!rep.first_error.empty()) fmt::print(err, "derail-hil replay: first failure: {}\n", rep.first_error);
  int status = t.send_failures > 0 ? 1 : 0;
  if (!o.record_log.empty()) {
    sleep_until_monotonic_ns(base.start_monotonic_ns + rep.duration_ns + static_cast<std::int64_t>(o.record_extra_s * 1e9));
    recorder.stop();
    std::uint64_t left_out = 0;
    const std::vector<candump::LoggedFrame> frames = recorder.frames(base, log.frames.front().iface, &left_out);
    const RecorderCounts c = recorder.counts();
    if (const candump::WriteResult w = candump::write_log_atomically(o.record_log, frames); !w.ok()) {
      fmt::print(err, "derail-hil replay: --record {}: {}\n", o.record_log, w.error);
      return 1;
    }
    fmt::print(out, "recorded {} frames ({} error frames, {} lost in the socket queue, {} before time 0) to {}\n",
               frames.size(), c.error_frames, c.queue_drops, left_out, o.record_log);
    if (c.queue_drops > 0) status = 1;
  }
  return status;
}

}  // namespace derail::hil
