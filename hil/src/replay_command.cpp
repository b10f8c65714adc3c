// run_bus_replay_command: see replay_command.hpp.
#include "derail/hil/replay_command.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <memory>

#include <fmt/format.h>

#include "derail/clocks/clocks.hpp"
#include "derail/files/output_target.hpp"
#include "derail/hil/bus_recorder.hpp"
#include "derail/hil/bus_replayer.hpp"
#include "derail/log_port/scan_words.hpp"

namespace derail::hil {
namespace {

using clocks::sleep_until_monotonic_ns;

}  // namespace

int run_bus_replay_command(const ReplayCommandOptions& o, std::FILE* out, std::FILE* err) {
  // The first pass: the span, the interface, the first bad line; nothing kept but those.
  const candump::ReadOptions read;  // the readers' clock rule: backward is an error, gaps over 1 h shortened
  LogBlockSource::OpenResult opened = LogBlockSource::open(o.input_log, read);
  if (!opened.ok()) {
    fmt::print(err, "derail-hil replay: {}: {}\n", o.input_log, opened.error);
    return 2;
  }
  LogBlockSource& source = *opened.source;
  LogSpan span;
  if (!source.scan(span)) {
    fmt::print(err, "derail-hil replay: {}: {}\n", o.input_log, source.error());
    return 2;
  }
  if (const std::string note = log_port::clock_adjustment_words(span.clock, read.max_gap_ns); !note.empty()) {
    fmt::print(err, "derail-hil replay: {}: {}\n", o.input_log, note);
  }
  if (o.loops == 0) {
    fmt::print(err, "derail-hil replay: --loop wants at least 1\n");
    return 2;
  }
  // A refused --record target before the bus is touched (RecordWriter::create checks it again).
  if (!o.record_log.empty()) {
    if (const files::OutputTarget target = files::classify_output_target(o.record_log, {o.input_log});
        target.kind == files::OutputTarget::Kind::refused) {
      fmt::print(err, "derail-hil replay: --record {}\n", target.error);
      return 2;
    }
  }
  BusReplayer replayer;
  if (const socketcan::Error e = replayer.open(o.iface); !e.ok()) {
    fmt::print(err, "derail-hil replay: --iface {}: {}\n", o.iface, e.message());
    return 1;
  }
  // The time base is fixed before the recorder starts: it writes each frame in the input's time
  // base as it comes.
  const ReplayTimeBase base = time_base_starting_in(static_cast<std::int64_t>(o.lead_s * 1e9), span.first_ns);
  std::unique_ptr<RecordWriter> writer;
  BusRecorder recorder;
  if (!o.record_log.empty()) {
    RecordWriter::OpenResult created = RecordWriter::create(o.record_log, base, span.iface, {o.input_log});
    if (!created.ok()) {
      fmt::print(err, "derail-hil replay: --record {}\n", created.error);
      return 2;
    }
    writer = std::move(created.writer);
    RecorderOptions ro;
    ro.iface = o.iface;
    ro.all_frames = o.record_all;
    if (const socketcan::Error e = recorder.start(ro, writer.get()); !e.ok()) {
      fmt::print(err, "derail-hil replay: --record on {}: {}\n", o.iface, e.message());
      return 1;
    }
  }
  ReplayOptions po;
  po.loops = o.loops;
  const ReplayReport rep = replayer.replay(source, span, base, po);
  if (source.failed() || source.frames_read() != span.frames * o.loops) {
    recorder.stop();  // the recording's temporary goes with its writer
    fmt::print(err, "derail-hil replay: {}: {}\n", o.input_log,
               source.failed()
                   ? source.error()
                   : fmt::format("the log changed while it was replayed ({} frames scanned, {} replayed in {} "
                                 "loops)",
                                 span.frames, source.frames_read(), o.loops));
    return 2;
  }
  const ReplayTiming& t = rep.timing;
  fmt::print(out,
             "derail-hil replay: {} frames x {} onto {} in {:.3f} s: {} sent, {} send failures, {} busy retries, "
             "{} CAN FD skipped\n"
             "timing error (send - scheduled): p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us\n",
             span.frames, o.loops, o.iface, static_cast<double>(rep.duration_ns) * 1e-9, t.frames_sent, t.send_failures,
             rep.busy_retries, rep.skipped_fd_frames, t.p50_us, t.p99_us, t.max_us);
  if (!rep.first_error.empty()) fmt::print(err, "derail-hil replay: first failure: {}\n", rep.first_error);
  int status = t.send_failures > 0 ? 1 : 0;
  if (writer != nullptr) {
    sleep_until_monotonic_ns(base.start_monotonic_ns + rep.duration_ns +
                             static_cast<std::int64_t>(o.record_extra_s * 1e9));
    recorder.stop();
    const RecorderCounts c = recorder.counts();
    if (const std::string e = writer->commit(); !e.empty()) {
      fmt::print(err, "derail-hil replay: --record {}\n", e);
      return 1;
    }
    fmt::print(out, "recorded {} frames ({} error frames, {} lost in the socket queue, {} before time 0) to {}\n",
               writer->frames_written(), c.error_frames, c.queue_drops, writer->left_out(), o.record_log);
    if (c.queue_drops > 0) status = 1;
  }
  return status;
}

double replay_duration_s(const ReplayCommandOptions& o) {
  LogBlockSource::OpenResult opened = LogBlockSource::open(o.input_log);
  LogSpan span;
  if (!opened.ok() || !opened.source->scan(span)) return 0.0;
  const std::size_t loops = std::max<std::size_t>(o.loops, 1);
  const std::int64_t end_ns =
      loop_start_offset_ns(span.first_ns, span.last_ns, static_cast<std::size_t>(span.frames), loops - 1) +
      (span.last_ns - span.first_ns);
  return static_cast<double>(end_ns) * 1e-9 + o.lead_s + (o.record_log.empty() ? 0.0 : o.record_extra_s);
}

}  // namespace derail::hil
