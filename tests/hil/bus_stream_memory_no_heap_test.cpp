// A streamed replay and a recording written as it comes take memory independent of the log's
// length: the heap allocations of a streamed replay (scan, two loops in blocks) and of a recording
// of as many frames, over a log of 10 000 frames and one of 100 000, are the same in count and
// bytes. The whole-log path they replace (load_log, BusReplayer::replay of the frames) is
// measured alongside: it grows by megabytes, so the guard does see a replay that keeps its log.
// Counted with the allocation guard (tests/support/alloc_guard.hpp); no bus: the frames go to a
// stand-in transmitter.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "derail/hil/bus_recorder.hpp"
#include "derail/hil/bus_replayer.hpp"
#include "support/alloc_guard.hpp"

namespace derail::hil {
namespace {

constexpr std::int64_t kLogT0 = 1'700'000'000'000'000'000;

struct Heap {
  std::size_t allocations = 0, bytes = 0;
};

class CountingTransmitter final : public CanTransmitter {
 public:
  int send(const can_frame* const*, const std::int64_t*, std::size_t count) override {
    sent += count;
    return static_cast<int>(count);
  }
  int set_up(bool) override { return 0; }
  std::size_t sent = 0;
};

std::string base_name() { return ::testing::TempDir() + "bus_stream_memory_" + std::to_string(::getpid()) + "_"; }

// `count` frames 10 µs apart (a storm: the log's length is its frames, not its seconds).
std::string write_log(std::size_t count) {
  std::vector<candump::LoggedFrame> frames(count);
  for (std::size_t k = 0; k < count; ++k) {
    frames[k].time_ns = kLogT0 + static_cast<std::int64_t>(k) * 10'000;
    frames[k].iface.assign("can0");
    frames[k].id = 0x110 + static_cast<std::uint32_t>(k % 3);
    frames[k].len = 8;
    for (std::size_t b = 0; b < 8; ++b) frames[k].data[b] = static_cast<std::uint8_t>(k + b);
  }
  const std::string path = base_name() + std::to_string(count) + ".in.log";
  EXPECT_TRUE(candump::write_log_atomically(path, frames).ok());
  return path;
}

std::vector<socketcan::RawFrame> received(std::size_t count, std::int64_t first_rx_ns) {
  std::vector<socketcan::RawFrame> raw(count);
  for (std::size_t k = 0; k < count; ++k) {
    raw[k].rx_time_ns = first_rx_ns + static_cast<std::int64_t>(k) * 10'000;
    raw[k].id = 0x210;
    raw[k].dlc = 8;
  }
  return raw;
}

Heap heap_of_streamed_replay_and_recording(std::size_t count) {
  const std::string log = write_log(count);
  const std::vector<socketcan::RawFrame> raw = received(count, 1'800'000'000'000'000'000);
  CountingTransmitter tx;
  Heap h;
  {
    const test::AllocGuard guard;
    LogBlockSource::OpenResult opened = LogBlockSource::open(log);
    EXPECT_TRUE(opened.ok()) << opened.error;
    LogSpan span;
    EXPECT_TRUE(opened.source->scan(span)) << opened.source->error();
    const ReplayTimeBase base = time_base_starting_in(1'000'000, span.first_ns);
    BusReplayer replayer;
    replayer.use_transmitter(&tx);
    ReplayOptions o;
    o.loops = 2;
    const ReplayReport rep = replayer.replay(*opened.source, span, base, o);
    EXPECT_EQ(rep.can_frames_sent, 2 * count);

    const ReplayTimeBase rx_base{0, 1'800'000'000'000'000'000, kLogT0};
    RecordWriter::OpenResult w = RecordWriter::create(base_name() + "recording.log", rx_base, span.iface);
    EXPECT_TRUE(w.ok()) << w.error;
    for (std::size_t at = 0; at < raw.size(); at += 256) {
      w.writer->take(std::span(raw).subspan(at, std::min<std::size_t>(256, raw.size() - at)));
    }
    EXPECT_EQ(w.writer->commit(), "");
    EXPECT_EQ(w.writer->frames_written(), count);
    h = {guard.allocations(), guard.bytes()};
  }
  EXPECT_EQ(tx.sent, 2 * count);
  return h;
}

Heap heap_of_whole_replay(std::size_t count) {
  const std::string log = write_log(count);
  CountingTransmitter tx;
  Heap h;
  {
    const test::AllocGuard guard;
    const candump::LoadedLog loaded = candump::load_log(log);
    const ReplayTimeBase base = time_base_starting_in(1'000'000, loaded.frames.front().time_ns);
    BusReplayer replayer;
    replayer.use_transmitter(&tx);
    ReplayOptions o;
    o.loops = 2;
    (void)replayer.replay(loaded.frames, {}, base, o);
    h = {guard.allocations(), guard.bytes()};
  }
  return h;
}

TEST(StreamedReplayMemory, HeapOfATenTimesLongerReplayAndRecordingIsTheSameWithin8AllocationsAnd4KiB) {
  const Heap short_run = heap_of_streamed_replay_and_recording(10'000);
  const Heap long_run = heap_of_streamed_replay_and_recording(100'000);
  EXPECT_LE(long_run.allocations, short_run.allocations + 8) << short_run.allocations << " vs " << long_run.allocations;
  EXPECT_LE(long_run.bytes, short_run.bytes + 4096) << short_run.bytes << " vs " << long_run.bytes;
  EXPECT_GT(short_run.allocations, 0U);
  // And the whole-log path grows with the log (90 000 frames more: ~9 MB of LoggedFrames alone).
  const Heap whole_short = heap_of_whole_replay(10'000);
  const Heap whole_long = heap_of_whole_replay(100'000);
  EXPECT_GT(whole_long.bytes, whole_short.bytes + 8'000'000) << whole_short.bytes << " vs " << whole_long.bytes;
  std::printf(
      "heap: streamed replay + recording %zu allocations / %zu bytes (10 000 frames), %zu / %zu (100 000); "
      "whole replay %zu / %zu (10 000 frames), %zu / %zu (100 000)\n",
      short_run.allocations, short_run.bytes, long_run.allocations, long_run.bytes, whole_short.allocations,
      whole_short.bytes, whole_long.allocations, whole_long.bytes);
}

}  // namespace
}  // namespace derail::hil
