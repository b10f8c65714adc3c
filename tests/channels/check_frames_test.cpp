// A paired channel's record on CAN (check_frames.hpp): every field survives the three frames at its extremes, a
// damaged, missing or interleaved frame drops its record only (counted) and the next record completes, and the
// frames are no input of a monitor.
#include "derail/monitor/check_frames.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/can_monitor.hpp"

namespace derail::monitor {
namespace {

ChannelCheck record(std::uint32_t tick) {
  return ChannelCheck{.tick = tick,
                      .input_count = static_cast<std::uint16_t>(tick % 7),
                      .previous_input_count = static_cast<std::uint16_t>(tick % 5),
                      .inputs_digest = 0x9E3779B9U * (tick + 1),
                      .report_hash = 0x85EBCA6BU * (tick + 3),
                      .state_hash = 0xC2B2AE35U * (tick + 5)};
}

std::array<can::CanFrame, 3> frames_of(PairRole role, const ChannelCheck& r) {
  const CheckFrames f = make_check_frames(role, r);
  EXPECT_TRUE(f.ok);
  return f.frames;
}

// Feeds frames and returns the records completed, in order.
std::vector<ChannelCheck> feed(CheckFrameAssembler& a, const std::vector<can::CanFrame>& frames) {
  std::vector<ChannelCheck> done;
  for (const can::CanFrame& f : frames) {
    ChannelCheck out{};
    if (a.accept(f, out) == CheckFrameResult::complete) done.push_back(out);
  }
  return done;
}

TEST(CheckFrames, EveryFieldRoundTripsAtItsExtremesForBothRoles) {
  const std::vector<ChannelCheck> extremes{
      {0, 0, 0, 0, 0, 0},
      {0xFFFFFFFFU, kMaxCheckInputCount, kMaxCheckInputCount, 0xFFFFFFFFU, 0xFFFFFFFFU, 0xFFFFFFFFU},
      {0x80000000U, 1, 1022, 0x00000001U, 0x0000FFFFU, 0x80000000U},
      {15, 512, 0, 0xFFFF0000U, 0xFFFF0000U, 1},
  };
  for (const PairRole role : {PairRole::master, PairRole::checker}) {
    CheckFrameAssembler a(role);
    for (const ChannelCheck& r : extremes) {
      const auto f = frames_of(role, r);
      for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(f[i].id, static_cast<std::uint32_t>(can::kChannelCheckMessages[static_cast<std::size_t>(role)][i]));
        EXPECT_EQ(f[i].data[1] & 0x0F, r.tick % 16) << "every frame's counter is the tick mod 16";
      }
      ChannelCheck out{};
      EXPECT_EQ(a.accept(f[0], out), CheckFrameResult::pending);
      EXPECT_EQ(a.accept(f[1], out), CheckFrameResult::pending);
      ASSERT_EQ(a.accept(f[2], out), CheckFrameResult::complete);
      EXPECT_EQ(out, r);
    }
    EXPECT_EQ(a.counters().records, extremes.size());
    EXPECT_EQ(a.counters().records_refused, 0U);
  }
}

TEST(CheckFrames, ACountAbove1023IsNotSent) {
  ChannelCheck r = record(4);
  r.input_count = 1024;
  EXPECT_FALSE(make_check_frames(PairRole::master, r).ok);
  r.input_count = 3;
  r.previous_input_count = 1024;
  EXPECT_FALSE(make_check_frames(PairRole::checker, r).ok);
}

TEST(CheckFrames, ABadCrcInAnyFrameDropsThatRecordOnlyAndIsCounted) {
  for (std::size_t bad = 0; bad < 3; ++bad) {
    CheckFrameAssembler a(PairRole::master);
    std::vector<can::CanFrame> bus;
    for (std::uint32_t tick = 10; tick < 13; ++tick) {
      auto f = frames_of(PairRole::master, record(tick));
      if (tick == 11) f[bad].data[0] ^= 0x01;
      bus.insert(bus.end(), f.begin(), f.end());
    }
    const std::vector<ChannelCheck> done = feed(a, bus);
    ASSERT_EQ(done.size(), 2U) << "bad frame " << bad;
    EXPECT_EQ(done[0], record(10));
    EXPECT_EQ(done[1], record(12));
    EXPECT_EQ(a.counters().bad_frames, 1U);
    EXPECT_EQ(a.counters().records_refused, 1U) << "bad frame " << bad;
  }
}

TEST(CheckFrames, ARecordWithAFrameMissingIsRefusedAndTheNextCompletes) {
  for (std::size_t missing = 0; missing < 3; ++missing) {
    CheckFrameAssembler a(PairRole::checker);
    std::vector<can::CanFrame> bus;
    for (std::uint32_t tick = 0; tick < 3; ++tick) {
      const auto f = frames_of(PairRole::checker, record(tick));
      for (std::size_t i = 0; i < 3; ++i)
        if (tick != 1 || i != missing) bus.push_back(f[i]);
    }
    const std::vector<ChannelCheck> done = feed(a, bus);
    ASSERT_EQ(done.size(), 2U) << "missing frame " << missing;
    EXPECT_EQ(done[1], record(2));
    EXPECT_EQ(a.counters().records_refused, 1U) << "missing frame " << missing;
    EXPECT_EQ(a.counters().out_of_order + a.counters().overtaken, 1U) << "missing frame " << missing;
  }
}

TEST(CheckFrames, InterleavedRecordsAreRefusedAndTheFollowingRecordCompletes) {
  CheckFrameAssembler a(PairRole::master);
  const auto r1 = frames_of(PairRole::master, record(1));
  const auto r2 = frames_of(PairRole::master, record(2));
  const auto r3 = frames_of(PairRole::master, record(3));
  std::vector<ChannelCheck> done = feed(a, {r1[0], r2[0], r1[1], r2[1], r1[2], r2[2]});
  EXPECT_TRUE(done.empty());
  EXPECT_EQ(a.counters().records_refused, 2U);
  EXPECT_EQ(a.counters().overtaken, 1U);
  done = feed(a, {r3[0], r3[1], r3[2]});
  ASSERT_EQ(done.size(), 1U);
  EXPECT_EQ(done[0], record(3));
  // One frame of another record in the middle (same ids, another counter).
  const auto r4 = frames_of(PairRole::master, record(4));
  const auto r5 = frames_of(PairRole::master, record(5));
  done = feed(a, {r4[0], r2[1], r4[1], r4[2], r5[0], r5[1], r5[2]});
  ASSERT_EQ(done.size(), 1U);
  EXPECT_EQ(done[0], record(5));
  EXPECT_EQ(a.counters().counter_mismatch, 2U);
  EXPECT_EQ(a.counters().records_refused, 3U);
}

TEST(CheckFrames, AFrameWhoseCounterIsNotItsTickIsRefused) {
  CheckFrameAssembler a(PairRole::master);
  auto f = frames_of(PairRole::master, record(7));
  can::ChannelCheckTick t{PairRole::master, 6, 2, 7, 8};  // counter 8 for tick 7
  f[0] = can::encode(t).frame;
  ChannelCheck out{};
  EXPECT_EQ(a.accept(f[0], out), CheckFrameResult::refused);
  EXPECT_EQ(a.accept(f[1], out), CheckFrameResult::refused);
  EXPECT_EQ(a.accept(f[2], out), CheckFrameResult::refused);
  EXPECT_EQ(a.counters().counter_mismatch, 1U);
  EXPECT_EQ(a.counters().records_refused, 1U);
}

TEST(CheckFrames, TheOwnRolesFramesAndOtherMessagesAreNotCheckFrames) {
  CheckFrameAssembler from_checker(PairRole::checker);
  ChannelCheck out{};
  for (const can::CanFrame& f : frames_of(PairRole::master, record(3)))
    EXPECT_EQ(from_checker.accept(f, out), CheckFrameResult::not_a_check_frame);
  EXPECT_EQ(from_checker.accept(can::encode(can::VehicleMotion{100.0, 0.0, true, 0}).frame, out),
            CheckFrameResult::not_a_check_frame);
  EXPECT_EQ(from_checker.accept(can::encode(can::DerailmentStatus{}).frame, out), CheckFrameResult::not_a_check_frame);
  const can::CanFrame unused{.id = 0x243, .dlc = 8, .data = {}};  // between the two channels' ids
  EXPECT_EQ(from_checker.accept(unused, out), CheckFrameResult::not_a_check_frame);
  EXPECT_EQ(from_checker.counters().records + from_checker.counters().records_refused, 0U);
}

// An unpaired monitor on a bus that carries a pair's records: they are neither inputs nor rejected frames.
TEST(CheckFrames, APeersRecordFramesAreNoInputOfAMonitorNorRejectedFrames) {
  MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  CanMonitor m(s, nullptr);
  for (const PairRole role : {PairRole::master, PairRole::checker})
    for (const can::CanFrame& f : frames_of(role, record(9))) m.receive(f, 1'000'000);
  EXPECT_EQ(m.counters().inputs_received, 0U);
  EXPECT_EQ(m.counters().inputs_rejected, 0U);
  EXPECT_EQ(m.decoder().total_reject_count(), 0U);
  EXPECT_EQ(m.decoder().unknown_id_count(), 0U);
  EXPECT_EQ(m.decoder().channel_check_frame_count(), 6U);
  TickFrames out;
  EXPECT_EQ(m.tick(5'000'000, out).flags & status_flag::frames_rejected_last_second, 0U);
  // An id the frame set does not know still is a rejected frame.
  m.receive(can::CanFrame{.id = 0x243, .dlc = 8, .data = {}}, 6'000'000);
  EXPECT_EQ(m.counters().inputs_rejected, 1U);
  EXPECT_EQ(m.decoder().unknown_id_count(), 1U);
}

}  // namespace
}  // namespace derail::monitor
