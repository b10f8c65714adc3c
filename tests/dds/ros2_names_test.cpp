// Under ROS 2 names (Naming::ros2) the derail samples travel on "rt/derail/..." as the types
// "derail_msgs::msg::dds_::Name_" a ROS 2 peer (rmw_cyclonedds) looks for, carrying every member of
// the native sample in the same order; the monitor itself, run with --dds-naming ros2, takes its
// input and publishes its status under these names.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "../support/spawned_process.hpp"
#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/ros2_types.hpp"
#include "derail/dds/writer.hpp"

namespace derail::dds {
namespace {

using std::chrono::milliseconds;
namespace proc = ::derail::test;  // spawned processes

// One member as the descriptor's serialiser sees it: where it is and how many bytes of what.
struct Member {
  std::uint32_t offset = 0;
  std::uint32_t element_bytes = 0;
  std::uint32_t count = 1;  // array length, 1 for a single value
  bool is_enum = false;     // a 4-byte enum (native) ...
  bool is_bool = false;
};

std::uint32_t value_bytes(std::uint32_t type) {
  switch (type) {
    case DDS_OP_VAL_1BY:
    case DDS_OP_VAL_BLN: return 1;
    case DDS_OP_VAL_2BY: return 2;
    case DDS_OP_VAL_4BY:
    case DDS_OP_VAL_ENU: return 4;
    case DDS_OP_VAL_8BY: return 8;
    default: return 0;  // not a type of these flat samples
  }
}

// The top-level members a descriptor serialises, from its ops (a flat struct: DLC header, ADR ops, RTS).
std::vector<Member> members(const dds_topic_descriptor_t& d) {
  std::vector<Member> out;
  // m_nops counts instructions, not words: walk the words to the RTS, one instruction at a time.
  std::uint32_t instructions = 0;
  for (std::uint32_t i = 0; instructions < d.m_nops && d.m_ops[i] != DDS_OP_RTS; ++instructions) {
    const std::uint32_t op = d.m_ops[i];
    if (DDS_OP(op) == DDS_OP_DLC) {
      i += 1;
      continue;
    }
    EXPECT_EQ(DDS_OP(op), DDS_OP_ADR) << d.m_typename << " op " << i;
    if (DDS_OP(op) != DDS_OP_ADR) break;
    Member m;
    m.offset = d.m_ops[i + 1];
    const std::uint32_t type = DDS_OP_TYPE(op);
    if (type == DDS_OP_VAL_ARR) {
      m.element_bytes = value_bytes(DDS_OP_SUBTYPE(op));
      m.count = d.m_ops[i + 2];
      i += 3;
    } else {
      m.element_bytes = value_bytes(type);
      m.is_enum = type == DDS_OP_VAL_ENU;
      m.is_bool = type == DDS_OP_VAL_BLN;
      i += type == DDS_OP_VAL_ENU ? 3 : 2;  // an enum carries its largest value
    }
    EXPECT_NE(m.element_bytes, 0U) << d.m_typename << " op " << i;
    out.push_back(m);
  }
  EXPECT_GE(out.size(), 6U) << d.m_typename;  // every sample has at least six members
  return out;
}

// rmw_cyclonedds's DDS type name of message "pkg::msg::Name": "pkg::msg::dds_::Name_".
std::string rmw_type_name(const std::string& idl_name) {
  const std::size_t last = idl_name.rfind("::");
  return idl_name.substr(0, last) + "::dds_::" + idl_name.substr(last + 2) + "_";
}

template <class T>
void expect_ros2_type(const char* generated_name, const char* expected) {
  const dds_topic_descriptor_t& ros2 = *Ros2Of<T>::descriptor();
  EXPECT_STREQ(ros2.m_typename, expected);
  EXPECT_EQ(rmw_type_name(generated_name), expected);
  // Same members in the same order: a value for a value, an array of as many, an enum as its uint8 code.
  const std::vector<Member> n = members(*TopicOf<T>::descriptor()), r = members(ros2);
  ASSERT_EQ(n.size(), r.size()) << expected;
  for (std::size_t i = 0; i < n.size(); ++i) {
    EXPECT_EQ(n[i].count, r[i].count) << expected << " member " << i;
    EXPECT_EQ(n[i].is_bool, r[i].is_bool) << expected << " member " << i;
    EXPECT_EQ(n[i].is_enum ? 1U : n[i].element_bytes, r[i].element_bytes) << expected << " member " << i;
  }
}

TEST(Ros2Names, TopicsAreTheRosTopicsUnderDerailWithTheRtPrefix) {
  EXPECT_EQ(topic_name(Topic::track_input, Naming::ros2), "rt/derail/track_input");
  EXPECT_EQ(topic_name(Topic::derailment_status, Naming::ros2), "rt/derail/status");
  EXPECT_EQ(topic_name(Topic::derailment_alert, Naming::ros2), "rt/derail/alert");
  EXPECT_EQ(topic_name(Topic::monitor_health, Naming::ros2), "rt/derail/health");
  EXPECT_EQ(topic_name(Topic::channel_check_a, Naming::ros2), "rt/derail/channel_check_a");
  EXPECT_EQ(topic_name(Topic::channel_check_b, Naming::ros2), "rt/derail/channel_check_b");
  EXPECT_EQ(topic_name(Topic::derailment_status, Naming::native), "derail_status");
  EXPECT_EQ(to_string(Naming::ros2), "ros2");
  EXPECT_EQ(parse_naming("native"), Naming::native);
  EXPECT_EQ(parse_naming("ROS2"), std::nullopt);
}

TEST(Ros2Names, TypesAreNamedAsRmwCycloneddsNamesThemAndCarryTheNativeMembersInOrder) {
  expect_ros2_type<TrackInput>(derail_msgs_msg_TrackInput_desc.m_typename, "derail_msgs::msg::dds_::TrackInput_");
  expect_ros2_type<DerailmentStatus>(derail_msgs_msg_DerailmentStatus_desc.m_typename,
                                     "derail_msgs::msg::dds_::DerailmentStatus_");
  expect_ros2_type<DerailmentAlert>(derail_msgs_msg_DerailmentAlert_desc.m_typename,
                                    "derail_msgs::msg::dds_::DerailmentAlert_");
  expect_ros2_type<MonitorHealth>(derail_msgs_msg_MonitorHealth_desc.m_typename,
                                  "derail_msgs::msg::dds_::MonitorHealth_");
  expect_ros2_type<ChannelCheck>(derail_msgs_msg_ChannelCheck_desc.m_typename, "derail_msgs::msg::dds_::ChannelCheck_");
}

// Every member the ROS 2 descriptor serialises is set to a value of its own (1-byte members 1, the
// enum codes' and booleans' valid value), the sample converted to native and back: each member's
// bytes are back. A member the conversion forgot comes back zero.
template <class T>
void expect_round_trip_keeps_every_member() {
  using Ros2 = typename Ros2Of<T>::Type;
  Ros2 sent{};
  auto* bytes = reinterpret_cast<unsigned char*>(&sent);
  const std::vector<Member> ms = members(*Ros2Of<T>::descriptor());
  unsigned char next = 0x11;
  for (const Member& m : ms)
    for (std::uint32_t k = 0; k < m.count * m.element_bytes; ++k)
      bytes[m.offset + k] = m.element_bytes == 1 ? 1 : next++;
  const T native = from_ros2<T>(sent);
  const Ros2 back = to_ros2(native);
  const auto* back_bytes = reinterpret_cast<const unsigned char*>(&back);
  for (std::size_t i = 0; i < ms.size(); ++i)
    EXPECT_EQ(std::memcmp(bytes + ms[i].offset, back_bytes + ms[i].offset, ms[i].count * ms[i].element_bytes), 0)
        << Ros2Of<T>::descriptor()->m_typename << " member " << i;
}

TEST(Ros2Names, NativeToRos2AndBackKeepsEveryMemberOfEveryType) {
  expect_round_trip_keeps_every_member<TrackInput>();
  expect_round_trip_keeps_every_member<DerailmentStatus>();
  expect_round_trip_keeps_every_member<DerailmentAlert>();
  expect_round_trip_keeps_every_member<MonitorHealth>();
  expect_round_trip_keeps_every_member<ChannelCheck>();
}

TEST(Ros2Names, EnumsTravelAsTheMessagesConstants) {
  DerailmentAlert a{};
  a.level = derail_ALERT_CRITICAL;
  a.reason = derail_REASON_CHANNEL_DISAGREEMENT;
  a.safe_speed_source = derail_SAFE_SPEED_AHEAD;
  const auto r = to_ros2(a);
  EXPECT_EQ(r.level, derail_msgs_msg_DerailmentAlert_Constants_LEVEL_CRITICAL);
  EXPECT_EQ(r.reason, derail_msgs_msg_DerailmentAlert_Constants_REASON_CHANNEL_DISAGREEMENT);
  EXPECT_EQ(r.safe_speed_source, derail_msgs_msg_DerailmentAlert_Constants_SAFE_SPEED_AHEAD);
}

class Ros2OnTheWire : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::uint32_t id = test::test_domain_id();
    const std::string tag = test::test_discovery_tag(::testing::UnitTest::GetInstance()->current_test_info()->name());
    ASSERT_EQ(domain_.open(id, loopback_domain_config_xml(id, tag)), DdsStatus::ok);
    ASSERT_EQ(ros2_.open(domain_, Naming::ros2), DdsStatus::ok);
    ASSERT_EQ(peer_.open(domain_, Naming::ros2), DdsStatus::ok);
    ASSERT_EQ(native_.open(domain_), DdsStatus::ok);
  }

  Domain domain_;
  Participant ros2_, peer_, native_;
};

// What a ROS 2 subscriber is offered: the DCPSPublication of the status writer, read from the
// built-in topic, names the ROS 2 topic and type; a reader of the raw ROS 2 type gets the sample.
TEST_F(Ros2OnTheWire, AStatusWriterIsDiscoveredUnderTheRos2TopicAndTypeAndItsSampleReadAsTheRos2Type) {
  Writer<DerailmentStatus> writer;
  ASSERT_EQ(writer.open(ros2_), DdsStatus::ok);
  const dds_entity_t topic =
      dds_create_topic(peer_.handle(), Ros2Of<DerailmentStatus>::descriptor(), "rt/derail/status", nullptr, nullptr);
  ASSERT_GT(topic, 0);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  const dds_entity_t raw = dds_create_reader(peer_.handle(), topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(raw, 0);
  const dds_entity_t publications =
      dds_create_reader(peer_.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  ASSERT_GT(publications, 0);

  std::string seen_topic, seen_type;
  ASSERT_TRUE(test::wait_until(
      [&] {
        void* samples[8] = {};
        dds_sample_info_t infos[8];
        const dds_return_t n = dds_take(publications, samples, infos, 8, 8);
        for (dds_return_t i = 0; i < n; ++i) {
          const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
          if (infos[i].valid_data && std::strncmp(e->topic_name, "rt/derail/", 10) == 0) {
            seen_topic = e->topic_name;
            seen_type = e->type_name;
          }
        }
        if (n > 0) dds_return_loan(publications, samples, n);
        return !seen_topic.empty() && writer.counters().readers_matched == 1;
      },
      milliseconds(5000)));
  EXPECT_EQ(seen_topic, "rt/derail/status");
  EXPECT_EQ(seen_type, "derail_msgs::msg::dds_::DerailmentStatus_");

  DerailmentStatus sent{};
  sent.sequence_number = 77;
  sent.level = derail_ALERT_WARNING;
  sent.dq_max = 0.8125;
  sent.wheel = 5;
  sent.dq[5] = 0.8125;
  sent.sum_y_kn[2] = -41.5;
  sent.track_quality_not_held_frames = 65535;
  ASSERT_EQ(writer.write(sent), DdsStatus::ok);
  Ros2Of<DerailmentStatus>::Type got{};
  ASSERT_TRUE(test::wait_until(
      [&] {
        void* p = &got;
        dds_sample_info_t info;
        return dds_take(raw, &p, &info, 1, 1) == 1 && info.valid_data;
      },
      milliseconds(3000)));
  EXPECT_EQ(got.sequence_number, 77U);
  EXPECT_EQ(got.level, derail_msgs_msg_DerailmentStatus_Constants_LEVEL_WARNING);
  EXPECT_EQ(got.dq_max, 0.8125);
  EXPECT_EQ(got.wheel, 5);
  EXPECT_EQ(got.dq[5], 0.8125);
  EXPECT_EQ(got.sum_y_kn[2], -41.5);
  EXPECT_EQ(got.track_quality_not_held_frames, 65535U);
}

// The monitor's input under ROS 2 names reaches a ROS 2-named reader, converted back to the native
// sample; a native reader on the same domain never matches it (another topic).
TEST_F(Ros2OnTheWire, TrackInputUnderRos2NamesReachesARos2ReaderAndNoNativeOne) {
  Writer<TrackInput> writer;
  Reader<TrackInput> reader, native_reader;
  ASSERT_EQ(reader.open(peer_), DdsStatus::ok);
  ASSERT_EQ(native_reader.open(native_), DdsStatus::ok);
  ASSERT_EQ(writer.open(ros2_), DdsStatus::ok);
  ASSERT_TRUE(test::wait_until([&] { return writer.counters().readers_matched == 1; }, milliseconds(5000)));
  const TrackInput sent = test::track_input(9, 212.5);
  ASSERT_EQ(writer.write(sent), DdsStatus::ok);
  std::array<TrackInput, 4> got{};
  std::size_t count = 0;
  ASSERT_TRUE(test::wait_until(
      [&] {
        count += reader.take(std::span<TrackInput>(got).subspan(count)).count;
        return count > 0;
      },
      milliseconds(3000)));
  EXPECT_EQ(count, 1U);
  EXPECT_EQ(got[0].sequence_number, 9U);
  EXPECT_EQ(got[0].speed_kmh, 212.5);
  EXPECT_EQ(got[0].curvature_per_m, sent.curvature_per_m);
  EXPECT_TRUE(got[0].preview_valid);
  std::this_thread::sleep_for(milliseconds(300));
  EXPECT_EQ(native_reader.counters().writers_alive, 0U);
  EXPECT_EQ(writer.counters().readers_matched, 1U);
}

// `derail monitor --dds --dds-naming ros2`: says so at start, takes rt/derail/track_input and
// publishes rt/derail/status with Y/Q in a 600 m curve at 80 km/h.
TEST(Ros2Monitor, TheMonitorTakesAndPublishesUnderRos2NamesWhenConfiguredSo) {
  const std::string tag = test::test_discovery_tag("ros2_monitor");
  const std::string base = ::testing::TempDir() + "derail_ros2_monitor_" + std::to_string(getpid());
  {
    std::ofstream(base + ".xml") << loopback_domain_config_xml(0, tag);  // the monitor's domain (0), our tag
    std::ofstream(base + ".toml") << "[prediction]\nenabled = false\n[interfaces]\ndds_naming = \"ros2\"\n";
  }
  Domain domain;
  ASSERT_EQ(domain.open(0, loopback_domain_config_xml(0, tag)), DdsStatus::ok);
  Participant participant;
  ASSERT_EQ(participant.open(domain, Naming::ros2), DdsStatus::ok);
  Writer<TrackInput> writer;
  Reader<DerailmentStatus> status;
  ASSERT_EQ(writer.open(participant), DdsStatus::ok);
  ASSERT_EQ(status.open(participant), DdsStatus::ok);

  const proc::Process monitor = proc::spawn(
      {DERAIL, "monitor", "--config", base + ".toml", "--dds", "--dds-config", base + ".xml", "--seconds", "5"},
      base + ".out");
  ASSERT_NE(monitor.pid, 0);
  ASSERT_TRUE(test::wait_until([&] { return proc::has_line(monitor.out, "derail monitor: on"); }, milliseconds(15000)))
      << proc::read_text(monitor.out);
  EXPECT_TRUE(proc::has_line(monitor.out, "ROS 2 names")) << proc::read_text(monitor.out);
  ASSERT_TRUE(test::wait_until([&] { return writer.counters().readers_matched == 1; }, milliseconds(5000)));
  std::this_thread::sleep_for(milliseconds(500));
  std::size_t statuses = 0;
  double dq_max = 0.0;
  std::array<DerailmentStatus, 16> got{};
  auto next = std::chrono::steady_clock::now();
  for (std::uint32_t n = 0; n < 200; ++n) {
    ASSERT_EQ(writer.write(test::track_input(n)), DdsStatus::ok);
    const TakeResult r = status.take(std::span<DerailmentStatus>(got));
    for (std::size_t i = 0; i < r.count; ++i) dq_max = std::max(dq_max, got[i].dq_max);
    statuses += r.count;
    next += milliseconds(10);
    std::this_thread::sleep_until(next);
  }
  EXPECT_EQ(proc::wait_exit(monitor), 0) << proc::read_text(monitor.out);
  EXPECT_GT(statuses, 200U) << "2 s of 200 Hz status expected";
  EXPECT_GT(dq_max, 0.01) << "the curve came in under ROS 2 names";
}

}  // namespace
}  // namespace derail::dds
