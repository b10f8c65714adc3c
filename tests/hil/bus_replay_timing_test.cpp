// The replay's pure arithmetic: scheduling offsets, batching, time-base conversion, loops and
// the timing-error percentiles (hil/include/derail/hil/replay_timing.hpp). No bus.
#include "derail/hil/replay_timing.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace derail::hil {
namespace {

TEST(ReplayTiming, FrameKIsDueAtStartPlusItsLogOffsetExactToTheNs) {
  const ReplayTimeBase base{5'000'000'000, 1'700'000'100'000'000'000, 1'600'000'000'123'456'789};
  EXPECT_EQ(scheduled_monotonic_ns(base.log_t0_ns, base), 5'000'000'000);
  EXPECT_EQ(scheduled_monotonic_ns(base.log_t0_ns + 2'500'000'001, base), 7'500'000'001);
}

TEST(ReplayTiming, ReceiveTimeMapsToTheInputLogTimeBaseExactToTheNs) {
  // A frame received 1.25 s after the start instant lands 1.25 s after t_0 in the log.
  const ReplayTimeBase base{42, 1'765'000'000'000'000'000, 1'700'000'000'000'137'000};
  EXPECT_EQ(to_log_time_ns(base.start_realtime_ns + 1'250'000'000, base), 1'700'000'001'250'137'000);
  // Before the start instant: before t_0 (the monitor runs before the first input frame).
  EXPECT_EQ(to_log_time_ns(base.start_realtime_ns - 200'000'000, base), 1'699'999'999'800'137'000);
  // Round trip with the schedule: a frame received exactly when due gets its logged time back.
  const std::int64_t logged = base.log_t0_ns + 3'000'000'007;
  const std::int64_t due_mono = scheduled_monotonic_ns(logged, base);
  const std::int64_t rx_real = base.start_realtime_ns + (due_mono - base.start_monotonic_ns);
  EXPECT_EQ(to_log_time_ns(rx_real, base), logged);
}

TEST(ReplayTiming, TimeBaseStartsLeadAfterNowOnBothClocks) {
  const ReplayTimeBase b = time_base_from(1'000, 9'000'000, 200, 77);
  EXPECT_EQ(b.start_monotonic_ns, 1'200);
  EXPECT_EQ(b.start_realtime_ns, 9'000'200);
  EXPECT_EQ(b.log_t0_ns, 77);
}

TEST(ReplayTiming, OffsetsAreFromTheFirstFrameAndNeverGoBack) {
  const std::array<std::int64_t, 5> times{1'000, 1'000, 1'500, 1'200, 2'000};  // one out of order
  std::array<std::int64_t, 5> offsets{};
  schedule_offsets_ns(times, offsets);
  EXPECT_EQ(offsets, (std::array<std::int64_t, 5>{0, 0, 500, 500, 1'000}));
}

TEST(ReplayTiming, EveryFrameDueAtAWakeUpIsInTheSameBatch) {
  const std::array<std::int64_t, 6> offsets{0, 0, 100, 100, 100, 250};
  EXPECT_EQ(due_end(offsets, 0, -1), 0U);  // woke early: nothing due
  EXPECT_EQ(due_end(offsets, 0, 0), 2U);   // both frames at 0
  EXPECT_EQ(due_end(offsets, 2, 99), 2U);
  EXPECT_EQ(due_end(offsets, 2, 100), 5U);  // the three at 100
  EXPECT_EQ(due_end(offsets, 2, 400), 6U);  // woke late: everything overdue goes at once
  EXPECT_EQ(due_end(offsets, 6, 400), 6U);
}

TEST(ReplayTiming, LoopsFollowEachOtherByOneLogLengthPlusOneMeanInterval) {
  // 11 frames over 1 s: mean interval 0.1 s, so loop 1 starts 1.1 s after loop 0.
  EXPECT_EQ(loop_start_offset_ns(5'000'000'000, 6'000'000'000, 11, 0), 0);
  EXPECT_EQ(loop_start_offset_ns(5'000'000'000, 6'000'000'000, 11, 1), 1'100'000'000);
  EXPECT_EQ(loop_start_offset_ns(5'000'000'000, 6'000'000'000, 11, 3), 3'300'000'000);
  // One frame: 1 ms apart.
  EXPECT_EQ(loop_start_offset_ns(7, 7, 1, 2), 2'000'000);
}

TEST(ReplayTiming, PercentilesAreNearestRankOfTheErrors) {
  std::vector<std::int64_t> errors;
  for (std::int64_t k = 100; k >= 1; --k) errors.push_back(k * 1'000);  // 1..100 µs, unsorted
  ReplayTiming t;
  summarise_timing_errors(errors, t);
  EXPECT_DOUBLE_EQ(t.p50_us, 50.0);
  EXPECT_DOUBLE_EQ(t.p99_us, 99.0);
  EXPECT_DOUBLE_EQ(t.max_us, 100.0);
  std::vector<std::int64_t> one{2'500};
  summarise_timing_errors(one, t);
  EXPECT_DOUBLE_EQ(t.p50_us, 2.5);
  EXPECT_DOUBLE_EQ(t.p99_us, 2.5);
  std::vector<std::int64_t> none;
  summarise_timing_errors(none, t);
  EXPECT_DOUBLE_EQ(t.max_us, 0.0);
}

}  // namespace
}  // namespace derail::hil
