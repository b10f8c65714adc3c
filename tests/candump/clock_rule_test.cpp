// The readers' clock rule (frame_stream.hpp): a timestamp earlier than the previous frame's is an
// error naming its line, or with accept_clock_steps a step that moves every later frame by the
// same amount; a gap longer than max_gap_ns is shortened to it the same way. Exact to the
// nanosecond: the adjusted times are integers.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "derail/candump/log_reader.hpp"

namespace derail::candump {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

std::vector<std::int64_t> times(const LoadedLog& log) {
  std::vector<std::int64_t> t;
  for (const LoggedFrame& f : log.frames) t.push_back(f.time_ns);
  return t;
}

TEST(ClockRule, BackwardTimestampIsAnErrorNamingItsLine) {
  const LoadedLog log = parse_log("(2.000000) can0 123#00\n(3.000000) can0 123#00\n(1.500000) can0 123#01\n");
  ASSERT_EQ(log.line_errors.size(), 1u);
  EXPECT_EQ(log.line_errors[0].line, 3u);
  EXPECT_EQ(log.line_errors[0].error, LineError::time_goes_backwards);
  EXPECT_EQ(log.first_error().rfind("line 3: timestamp earlier than the previous frame's", 0), 0u) << log.first_error();
  EXPECT_EQ(times(log), (std::vector<std::int64_t>{2 * kS, 3 * kS}));
}

TEST(ClockRule, EqualTimestampsAreNoStep) {
  const LoadedLog log = parse_log("(2.000000) can0 123#00\n(2.000000) can0 124#00\n");
  EXPECT_TRUE(log.ok()) << log.first_error();
  EXPECT_FALSE(log.clock.any());
}

TEST(ClockRule, AcceptedStepMovesEveryLaterFrameLaterByTheStep) {
  ReadOptions o;
  o.accept_clock_steps = true;
  const LoadedLog log =
      parse_log("(10.000000) can0 123#00\n(4.000000) can0 123#01\n(4.250000) can0 123#02\n(3.000000) can0 123#03\n", o);
  ASSERT_TRUE(log.ok()) << log.first_error();
  // 4.0 -> 10.0 (the step is 6 s), 4.25 -> 10.25, 3.0 + 6 = 9.0 < 10.25 -> another step of 1.25 s.
  EXPECT_EQ(times(log), (std::vector<std::int64_t>{10 * kS, 10 * kS, 10 * kS + kS / 4, 10 * kS + kS / 4}));
  EXPECT_EQ(log.clock.clock_steps, 2u);
  EXPECT_EQ(log.clock.first_step_line, 2u);
  EXPECT_EQ(log.clock.largest_step_ns, 6 * kS);
}

TEST(ClockRule, GapLongerThanTheLimitIsShortenedToItAndLaterFramesFollow) {
  ReadOptions o;
  o.max_gap_ns = 60 * kS;
  const LoadedLog log = parse_log(
      "(1.000000) can0 123#00\n(1001.000000) can0 123#01\n(1002.000000) can0 123#02\n(1062.000000) can0 001#\n", o);
  ASSERT_TRUE(log.ok()) << log.first_error();
  // 1000 s of silence becomes 60 s; the next second stays a second; a gap of exactly 60 s stays.
  EXPECT_EQ(times(log), (std::vector<std::int64_t>{1 * kS, 61 * kS, 62 * kS, 122 * kS}));
  EXPECT_EQ(log.clock.gaps_shortened, 1u);
  EXPECT_EQ(log.clock.first_gap_line, 2u);
  EXPECT_EQ(log.clock.longest_gap_ns, 1000 * kS);
}

TEST(ClockRule, DefaultLimitIsAnHourAndAnHourItselfStays) {
  const LoadedLog log = parse_log("(1.000000) can0 123#00\n(3601.000000) can0 123#01\n(7202.000000) can0 123#02\n");
  ASSERT_TRUE(log.ok()) << log.first_error();
  EXPECT_EQ(times(log), (std::vector<std::int64_t>{1 * kS, 3601 * kS, 7201 * kS}));
  EXPECT_EQ(log.clock.gaps_shortened, 1u);
}

TEST(ClockRule, ShiftedTimeBeyondTheRangeIsAnErrorNotAnOverflow) {
  ReadOptions o;
  o.accept_clock_steps = true;
  o.max_gap_ns = INT64_MAX;
  // A step of almost the whole range, then a frame near its top: moved later it would overflow.
  const LoadedLog log =
      parse_log("(9223372000.000000) can0 123#00\n(0.000001) can0 123#01\n(9223372036.000000) can0 123#02\n", o);
  ASSERT_EQ(log.line_errors.size(), 1u);
  EXPECT_EQ(log.line_errors[0].line, 3u);
  EXPECT_EQ(log.line_errors[0].error, LineError::timestamp_out_of_range);
}

TEST(ClockRule, ErrorFramesFollowTheSameClock) {
  const LoadedLog log = parse_log("(5.000000) can0 123#00\n(4.000000) can0 20000080#0000000000000000\n");
  ASSERT_EQ(log.line_errors.size(), 1u);
  EXPECT_EQ(log.line_errors[0].error, LineError::time_goes_backwards);
}

}  // namespace
}  // namespace derail::candump
