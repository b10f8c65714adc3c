// A paired channel's record as its DDS sample (linux_port dds_samples.hpp): every field survives both ways at its
// extremes, and each role writes its own topic.
#include <gtest/gtest.h>

#include <vector>

#include "derail/linux_port/dds_samples.hpp"

namespace derail::linux_port {
namespace {

TEST(CheckDdsSample, EveryFieldRoundTripsAtItsExtremes) {
  const std::vector<monitor::ChannelCheck> records{
      {0, 0, 0, 0, 0, 0},
      {0xFFFFFFFFU, 0xFFFF, 0xFFFF, 0xFFFFFFFFU, 0xFFFFFFFFU, 0xFFFFFFFFU},
      {0x80000000U, 1024, 1, 0x9E3779B9U, 0x85EBCA6BU, 0xC2B2AE35U},
  };
  for (const monitor::ChannelCheck& r : records) {
    const dds::ChannelCheck s = check_sample(r);
    EXPECT_EQ(s.tick, r.tick);
    EXPECT_EQ(s.input_count, r.input_count);
    EXPECT_EQ(s.previous_input_count, r.previous_input_count);
    EXPECT_EQ(s.inputs_digest, r.inputs_digest);
    EXPECT_EQ(s.report_hash, r.report_hash);
    EXPECT_EQ(s.state_hash, r.state_hash);
    EXPECT_EQ(channel_check(s), r);
  }
}

TEST(CheckDdsSample, EachRoleWritesItsOwnTopic) {
  EXPECT_EQ(check_topic(monitor::PairRole::master), dds::Topic::channel_check_a);
  EXPECT_EQ(check_topic(monitor::PairRole::checker), dds::Topic::channel_check_b);
  EXPECT_EQ(dds::topic_name(check_topic(monitor::other_role(monitor::PairRole::master))), "derail_channel_check_b");
}

}  // namespace
}  // namespace derail::linux_port
