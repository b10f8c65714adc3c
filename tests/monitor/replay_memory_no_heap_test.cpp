// A replay's memory does not grow with its log: the heap allocations of `derail replay --out` over
// a 2 s and a 20 s log (ten times the frames, ticks and output) are the same in count and bytes.
// Counted with the allocation guard (tests/support/alloc_guard.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "derail/linux_port/replay_command.hpp"
#include "replay_log_support.hpp"
#include "support/alloc_guard.hpp"

namespace derail::linux_port {
namespace {

struct Heap {
  std::size_t allocations = 0, bytes = 0;
};

Heap heap_of_replay(double seconds) {
  const std::string dir = ::testing::TempDir() + "replay_memory_" + std::to_string(::getpid()) + "_";
  const std::string log = dir + std::to_string(static_cast<int>(seconds)) + ".in.log";
  test::write_text(log, test::recorded_inputs(seconds));
  ReplayOptions o;
  o.input = log;
  o.output = dir + "out.log";
  o.quiet = true;  // the timeline's lines are strings formatted as it goes, one a second
  std::FILE* null = std::fopen("/dev/null", "w");
  Heap h;
  {
    const test::AllocGuard guard;
    EXPECT_EQ(run_monitor_replay_command(o, null, null), 0);
    h = {guard.allocations(), guard.bytes()};
  }
  std::fclose(null);
  return h;
}

TEST(ReplayMemory, HeapOfATenTimesLongerLogIsTheSameWithin8AllocationsAnd4KiB) {
  const Heap short_run = heap_of_replay(2.0);
  const Heap long_run = heap_of_replay(20.0);
  // A replay that loads its log and keeps its output asks for about 10 times the bytes (over 1 MB
  // more for these 18 s).
  EXPECT_LE(long_run.allocations, short_run.allocations + 8) << short_run.allocations << " vs " << long_run.allocations;
  EXPECT_LE(long_run.bytes, short_run.bytes + 4096) << short_run.bytes << " vs " << long_run.bytes;
  EXPECT_GT(short_run.allocations, 0u);
}

}  // namespace
}  // namespace derail::linux_port
