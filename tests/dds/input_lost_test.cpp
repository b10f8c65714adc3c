// Input-lost detection on a derail_track_input reader: no writer, incompatible QoS, deadline missed when the
// writer stops, writer deleted (liveliness). Every wait is bounded; the file runs in a few s.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <thread>

#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/writer.hpp"

namespace derail::dds {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kMatchTimeout{5000};

class InputLost : public ::testing::Test {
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

  // Writes every 10 ms for `duration`, draining the reader as the I/O thread would.
  void publish_for(Writer<TrackInput>& writer, Reader<TrackInput>& reader, milliseconds duration) {
    std::array<TrackInput, 16> sink{};
    const auto end = std::chrono::steady_clock::now() + duration;
    while (std::chrono::steady_clock::now() < end) {
      ASSERT_EQ(writer.write(test::track_input(sequence_++)), DdsStatus::ok);
      std::this_thread::sleep_for(milliseconds(10));
      reader.take(sink);
    }
    ASSERT_TRUE(test::wait_until([&] { return reader.take(sink).count == 0 && reader.counters().samples_taken > 0; },
                                 milliseconds(1000)));
  }

  Domain domain_;
  Participant publisher_;
  Participant subscriber_;
  std::uint32_t sequence_ = 0;
};

TEST_F(InputLost, NoWriterIsInputLost) {
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  std::this_thread::sleep_for(milliseconds(300));  // 3 deadlines
  EXPECT_EQ(reader.input_state(), InputState::no_writer);
  EXPECT_TRUE(is_input_lost(reader.input_state()));
  EXPECT_EQ(reader.counters().writers_matched, 0U);
  // Cyclone counts deadlines per received instance: with nothing ever received there is no
  // deadline-missed event, which is why input_state() also looks at the writers.
  EXPECT_EQ(reader.counters().deadline_missed, 0U);
}

TEST_F(InputLost, WriterWithoutSamplesIsStillInputLost) {
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher_), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until([&] { return reader.counters().writers_alive == 1; }, kMatchTimeout));
  EXPECT_EQ(reader.input_state(), InputState::waiting_for_first_sample);
  EXPECT_TRUE(is_input_lost(reader.input_state()));
}

TEST_F(InputLost, IncompatibleDeadlineIsDetectedOnBothSides) {
  TopicQos offered = default_topic_qos(Topic::track_input);
  offered.deadline = milliseconds(1000);  // weaker than the reader's 100 ms request
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher_, offered), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until([&] { return reader.counters().incompatible_qos > 0; }, kMatchTimeout));
  EXPECT_TRUE(test::wait_until([&] { return writer.counters().incompatible_qos > 0; }, kMatchTimeout));
  EXPECT_EQ(reader.counters().writers_matched, 0U);
  EXPECT_EQ(reader.input_state(), InputState::incompatible_qos);
  // What the writer sends never arrives.
  ASSERT_EQ(writer.write(test::track_input(1)), DdsStatus::ok);
  std::this_thread::sleep_for(milliseconds(200));
  std::array<TrackInput, 4> out{};
  EXPECT_EQ(reader.take(out).count, 0U);
  EXPECT_TRUE(is_input_lost(reader.input_state()));
}

TEST_F(InputLost, DeadlineMissedWhenTheWriterStopsAndClearedByTheNextSample) {
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher_), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until([&] { return writer.counters().readers_matched == 1; }, kMatchTimeout));
  publish_for(writer, reader, milliseconds(300));
  EXPECT_EQ(reader.input_state(), InputState::ok);
  const std::uint32_t missed_while_publishing = reader.counters().deadline_missed;

  // The writer stays alive but silent: deadline 100 ms.
  const auto stopped = std::chrono::steady_clock::now();
  ASSERT_TRUE(test::wait_until([&] { return reader.counters().deadline_missed > missed_while_publishing; },
                               milliseconds(2000)));
  const auto detected_after = std::chrono::steady_clock::now() - stopped;
  EXPECT_LT(detected_after, milliseconds(500));
  EXPECT_EQ(reader.input_state(), InputState::deadline_missed);
  EXPECT_GT(reader.counters().input_lost_events(), 0U);
  EXPECT_EQ(reader.counters().writers_alive, 1U);  // silent, not gone
  // The offering side notices too.
  EXPECT_TRUE(test::wait_until([&] { return writer.counters().deadline_missed > 0; }, milliseconds(1000)));

  // Publishing again clears the state.
  publish_for(writer, reader, milliseconds(50));
  EXPECT_EQ(reader.input_state(), InputState::ok);
}

TEST_F(InputLost, WriterDeletedIsLivelinessLostWithinBoundedTime) {
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher_), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until([&] { return reader.counters().writers_alive == 1; }, kMatchTimeout));
  publish_for(writer, reader, milliseconds(100));
  EXPECT_EQ(reader.input_state(), InputState::ok);

  const auto deleted = std::chrono::steady_clock::now();
  writer.close();
  ASSERT_TRUE(test::wait_until([&] { return reader.counters().writers_lost == 1; }, milliseconds(2000)));
  EXPECT_LT(std::chrono::steady_clock::now() - deleted, milliseconds(1000));
  EXPECT_EQ(reader.counters().writers_alive, 0U);
  EXPECT_EQ(reader.input_state(), InputState::no_writer);
  EXPECT_GE(reader.counters().input_lost_events(), 1U);
}

TEST_F(InputLost, ParticipantDeletedIsLivelinessLost) {
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber_), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher_), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until([&] { return reader.counters().writers_alive == 1; }, kMatchTimeout));
  publisher_.close();  // takes the writer with it
  ASSERT_TRUE(test::wait_until([&] { return reader.counters().writers_lost == 1; }, milliseconds(2000)));
  EXPECT_EQ(reader.input_state(), InputState::no_writer);
}

}  // namespace
}  // namespace derail::dds
