// A writer participant and a reader participant on one explicit loopback domain exchange every
// topic; the values arrive unchanged.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <span>

#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/topic_qos.hpp"
#include "derail/dds/writer.hpp"

namespace derail::dds {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kMatchTimeout{5000};
constexpr milliseconds kDeliveryTimeout{3000};

class PubSub : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::uint32_t id = test::test_domain_id();
    ASSERT_EQ(
        domain_.open(
            id, loopback_domain_config_xml(
                    id, test::test_discovery_tag(::testing::UnitTest::GetInstance()->current_test_info()->name()))),
        DdsStatus::ok);
    ASSERT_EQ(publisher_.open(domain_), DdsStatus::ok);
    ASSERT_EQ(subscriber_.open(domain_), DdsStatus::ok);
  }

  // Writes `sample` once matched and returns what the reader took.
  template <class T>
  T round_trip(const T& sample) {
    Writer<T> writer;
    Reader<T> reader;
    EXPECT_EQ(reader.open(subscriber_), DdsStatus::ok);
    EXPECT_EQ(writer.open(publisher_), DdsStatus::ok);
    EXPECT_TRUE(test::wait_until(
        [&] { return writer.counters().readers_matched == 1 && reader.counters().writers_alive == 1; }, kMatchTimeout));
    EXPECT_EQ(writer.write(sample), DdsStatus::ok);
    std::array<T, 4> got{};
    std::size_t count = 0;
    EXPECT_TRUE(test::wait_until(
        [&] {
          const TakeResult r = reader.take(std::span<T>(got).subspan(count));
          EXPECT_EQ(r.status, DdsStatus::ok);
          count += r.count;
          return count > 0;
        },
        kDeliveryTimeout));
    EXPECT_EQ(count, 1U);
    EXPECT_EQ(reader.counters().samples_taken, 1U);
    EXPECT_EQ(writer.counters().samples_written, 1U);
    return got[0];
  }

  Domain domain_;
  Participant publisher_;
  Participant subscriber_;
};

// The interface: one input topic, derail_track_input, the three outputs and a paired channel's records, one topic
// per channel (io/idl/derail.idl).
TEST(PubSubInterface, TopicNamesAreThoseOfTheIdl) {
  static_assert(kTopicCount == 6);
  EXPECT_EQ(topic_name(Topic::channel_check_a), "derail_channel_check_a");
  EXPECT_EQ(topic_name(Topic::channel_check_b), "derail_channel_check_b");
  EXPECT_STREQ(TopicOf<ChannelCheck>::descriptor()->m_typename, "derail::ChannelCheck");
  static_assert(TopicOf<ChannelCheck>::travels_on(Topic::channel_check_b));
  static_assert(!TopicOf<ChannelCheck>::travels_on(Topic::derailment_status));
  static_assert(!TopicOf<DerailmentStatus>::travels_on(Topic::channel_check_a));
  EXPECT_EQ(topic_name(Topic::track_input), "derail_track_input");
  EXPECT_EQ(topic_name(Topic::derailment_status), "derail_status");
  EXPECT_EQ(topic_name(Topic::derailment_alert), "derail_alert");
  EXPECT_EQ(topic_name(Topic::monitor_health), "derail_health");
  EXPECT_EQ(TopicOf<TrackInput>::topic, Topic::track_input);
  EXPECT_STREQ(TopicOf<TrackInput>::descriptor()->m_typename, "derail::TrackInput");
  EXPECT_STREQ(TopicOf<DerailmentStatus>::descriptor()->m_typename, "derail::DerailmentStatus");
  EXPECT_STREQ(TopicOf<DerailmentAlert>::descriptor()->m_typename, "derail::DerailmentAlert");
  EXPECT_STREQ(TopicOf<MonitorHealth>::descriptor()->m_typename, "derail::MonitorHealth");
}

TEST(PubSubInterface, TrackInputQosIsReliableKeepLastWithTheSpeedDeadline) {
  const TopicQos qos = default_topic_qos(Topic::track_input);
  EXPECT_EQ(qos.reliability, Reliability::reliable);
  EXPECT_EQ(qos.durability, Durability::volatile_kind);
  EXPECT_EQ(qos.history_depth, 8);
  EXPECT_EQ(qos.deadline, milliseconds(100));
  EXPECT_EQ(qos.liveliness_lease, std::chrono::seconds(1));
}

// Each channel's records on its own topic: a reader of channel A's topic never sees channel B's writer, and a
// record arrives whole on B's.
TEST_F(PubSub, ChannelCheckTravelsOnTheTopicOfItsChannelOnly) {
  Writer<ChannelCheck> writer_b;
  Reader<ChannelCheck> reader_a;
  Reader<ChannelCheck> reader_b;
  ASSERT_EQ(reader_a.open(subscriber_, Topic::channel_check_a), DdsStatus::ok);
  ASSERT_EQ(reader_b.open(subscriber_, Topic::channel_check_b), DdsStatus::ok);
  ASSERT_EQ(writer_b.open(publisher_, Topic::channel_check_b), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until(
      [&] { return writer_b.counters().readers_matched == 1 && reader_b.counters().writers_alive == 1; },
      kMatchTimeout));
  const ChannelCheck sent{.tick = 0xFFFFFFFFU,
                          .input_count = 65535,
                          .previous_input_count = 1024,
                          .inputs_digest = 0x9E3779B9U,
                          .report_hash = 0x85EBCA6BU,
                          .state_hash = 1};
  ASSERT_EQ(writer_b.write(sent), DdsStatus::ok);
  std::array<ChannelCheck, 4> got{};
  std::size_t count = 0;
  ASSERT_TRUE(test::wait_until(
      [&] {
        count += reader_b.take(std::span<ChannelCheck>(got).subspan(count)).count;
        return count > 0;
      },
      kDeliveryTimeout));
  ASSERT_EQ(count, 1U);
  EXPECT_EQ(got[0].tick, sent.tick);
  EXPECT_EQ(got[0].input_count, sent.input_count);
  EXPECT_EQ(got[0].previous_input_count, sent.previous_input_count);
  EXPECT_EQ(got[0].inputs_digest, sent.inputs_digest);
  EXPECT_EQ(got[0].report_hash, sent.report_hash);
  EXPECT_EQ(got[0].state_hash, sent.state_hash);
  EXPECT_EQ(reader_a.counters().writers_alive, 0U);
  EXPECT_EQ(reader_a.take(std::span<ChannelCheck>(got)).count, 0U);
  // A type opens on its own topics only.
  Writer<ChannelCheck> misplaced;
  EXPECT_EQ(misplaced.open(publisher_, Topic::derailment_status), DdsStatus::topic_create_failed);
}

TEST_F(PubSub, TrackInput) {
  const TrackInput sent{.sequence_number = 70000,
                        .time_ns = 1234567890123,
                        .speed_kmh = 123.45,
                        .accel_mps2 = -0.75,
                        .speed_valid = true,
                        .curvature_per_m = 1.0 / 600.0,
                        .cant_mm = 150.5,
                        .geometry_valid = true,
                        .preview_distance_m = 812.5,
                        .preview_curvature_per_m = -1.0 / 350.0,
                        .preview_cant_mm = 120,
                        .preview_valid = true};
  const TrackInput got = round_trip(sent);
  EXPECT_EQ(got.sequence_number, 70000U);
  EXPECT_EQ(got.time_ns, 1234567890123);
  EXPECT_EQ(got.speed_kmh, 123.45);
  EXPECT_EQ(got.accel_mps2, -0.75);
  EXPECT_TRUE(got.speed_valid);
  EXPECT_EQ(got.curvature_per_m, 1.0 / 600.0);
  EXPECT_EQ(got.cant_mm, 150.5);
  EXPECT_TRUE(got.geometry_valid);
  EXPECT_EQ(got.preview_distance_m, 812.5);
  EXPECT_EQ(got.preview_curvature_per_m, -1.0 / 350.0);
  EXPECT_EQ(got.preview_cant_mm, 120);
  EXPECT_TRUE(got.preview_valid);
}

// Each part's validity travels on its own: invalid parts are not promoted to valid.
TEST_F(PubSub, TrackInputValidityFlagsTravelIndependently) {
  TrackInput sent = test::track_input(3);
  sent.speed_valid = false;
  sent.geometry_valid = true;
  sent.preview_valid = false;
  const TrackInput got = round_trip(sent);
  EXPECT_FALSE(got.speed_valid);
  EXPECT_TRUE(got.geometry_valid);
  EXPECT_FALSE(got.preview_valid);
  EXPECT_EQ(got.preview_distance_m, sent.preview_distance_m);
}

TEST_F(PubSub, DerailmentStatus) {
  DerailmentStatus sent{};
  sent.sequence_number = 4000000000U;
  sent.time_ns = 1234567890123;
  sent.level = derail_ALERT_WARNING;
  sent.dq_max = 0.8125;
  sent.wheel = 5;
  sent.flags = 0x1A5;
  sent.dq_limit = 0.8;
  for (int i = 0; i < 8; ++i) sent.dq[i] = 0.1 * i - 0.3;
  for (int i = 0; i < 4; ++i) sent.sum_y_kn[i] = 12.5 * i - 20;
  const DerailmentStatus got = round_trip(sent);
  EXPECT_EQ(got.sequence_number, sent.sequence_number);
  EXPECT_EQ(got.time_ns, sent.time_ns);
  EXPECT_EQ(got.level, derail_ALERT_WARNING);
  EXPECT_EQ(got.dq_max, sent.dq_max);
  EXPECT_EQ(got.wheel, 5);
  EXPECT_EQ(got.flags, 0x1A5);
  EXPECT_EQ(got.dq_limit, 0.8);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(got.dq[i], sent.dq[i]) << "wheel " << i;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(got.sum_y_kn[i], sent.sum_y_kn[i]) << "axle " << i;
}

TEST_F(PubSub, DerailmentAlert) {
  const DerailmentAlert sent{.sequence_number = 11,
                             .time_ns = -5,
                             .level = derail_ALERT_CRITICAL,
                             .dq = 1.25,
                             .wheel = 7,
                             .reason = derail_REASON_DQ_PREDICTED_AHEAD,
                             .time_to_limit_s = 3.5,
                             .safe_speed_kmh = 87.25,
                             .safe_speed_source = derail_SAFE_SPEED_AHEAD};
  const DerailmentAlert got = round_trip(sent);
  EXPECT_EQ(got.sequence_number, 11U);
  EXPECT_EQ(got.time_ns, -5);
  EXPECT_EQ(got.level, derail_ALERT_CRITICAL);
  EXPECT_EQ(got.dq, 1.25);
  EXPECT_EQ(got.wheel, 7);
  EXPECT_EQ(got.reason, derail_REASON_DQ_PREDICTED_AHEAD);
  EXPECT_EQ(got.time_to_limit_s, 3.5);
  EXPECT_EQ(got.safe_speed_kmh, 87.25);
}

TEST_F(PubSub, MonitorHealth) {
  const MonitorHealth sent{.sequence_number = 9,
                           .time_ns = 99,
                           .overruns = 2,
                           .cycle_p50_us = 40,
                           .cycle_p99_us = 120,
                           .cycle_max_us = 900,
                           .rejected_frames = 70000,
                           .dds_input_lost = 3,
                           .fault = 2};
  const MonitorHealth got = round_trip(sent);
  EXPECT_EQ(got.sequence_number, 9U);
  EXPECT_EQ(got.time_ns, 99);
  EXPECT_EQ(got.overruns, 2U);
  EXPECT_EQ(got.cycle_p50_us, 40U);
  EXPECT_EQ(got.cycle_p99_us, 120U);
  EXPECT_EQ(got.cycle_max_us, 900U);
  EXPECT_EQ(got.rejected_frames, 70000U);
  EXPECT_EQ(got.dds_input_lost, 3U);
  EXPECT_EQ(got.fault, 2U);
}

// Samples arrive in order, and take_into hands them to a ring as the I/O thread would.
TEST_F(PubSub, SamplesInOrderThroughTheRing) {
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher_), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until([&] { return writer.counters().readers_matched == 1; }, kMatchTimeout));
  // Fewer than the history depth of 8, so none is overwritten before it is taken.
  for (std::uint32_t i = 0; i < 6; ++i) {
    ASSERT_EQ(writer.write(test::track_input(i, 10.0 * i)), DdsStatus::ok);
  }
  ring::SpscRing<TrackInput, 8> ring;
  std::size_t taken = 0;
  ASSERT_TRUE(test::wait_until(
      [&] {
        taken += reader.take_into(ring).count;
        return taken == 6;
      },
      kDeliveryTimeout));
  for (std::uint32_t i = 0; i < 6; ++i) {
    TrackInput m{};
    ASSERT_TRUE(ring.try_pop(m));
    EXPECT_EQ(m.sequence_number, i);
    EXPECT_EQ(m.speed_kmh, 10.0 * i);
    EXPECT_EQ(m.curvature_per_m, 1.0 / 600.0);
  }
  EXPECT_TRUE(ring.empty());
  EXPECT_EQ(reader.input_state(), InputState::ok);
}

TEST_F(PubSub, TransientLocalAlertReachesALateReader) {
  Writer<DerailmentAlert> writer;
  ASSERT_EQ(writer.open(publisher_), DdsStatus::ok);
  ASSERT_EQ(writer.write({.sequence_number = 1,
                          .time_ns = 0,
                          .level = derail_ALERT_CAUTION,
                          .dq = 0.7,
                          .wheel = 0,
                          .reason = derail_REASON_DQ_NOW,
                          .time_to_limit_s = -1,
                          .safe_speed_kmh = 0,
                          .safe_speed_source = derail_SAFE_SPEED_CURRENT_SPEED}),
            DdsStatus::ok);
  Reader<DerailmentAlert> reader;  // joins after the write
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  std::array<DerailmentAlert, 2> got{};
  ASSERT_TRUE(test::wait_until([&] { return reader.take(got).count == 1; }, kDeliveryTimeout));
  EXPECT_EQ(got[0].level, derail_ALERT_CAUTION);
  EXPECT_EQ(got[0].time_to_limit_s, -1);
}

TEST(PubSubClosed, OperationsOnUnopenedEntitiesReportNotOpen) {
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  Participant participant;
  EXPECT_EQ(writer.open(participant), DdsStatus::not_open);
  EXPECT_EQ(reader.open(participant), DdsStatus::not_open);
  EXPECT_EQ(writer.write({}), DdsStatus::not_open);
  std::array<TrackInput, 1> out{};
  EXPECT_EQ(reader.take(out).status, DdsStatus::not_open);
  EXPECT_EQ(reader.input_state(), InputState::no_writer);
}

}  // namespace
}  // namespace derail::dds
