// "DDS publisher gone -> inputs lost", in one process on a loopback-only domain:
// a derail_track_input publisher at 100 Hz -> DdsBridge (I/O thread) -> a 200 Hz Monitor thread
// (as `derail monitor --dds` runs it) -> derail_status / derail_alert subscribers. While the
// publisher runs, status arrives at ~200 Hz, level normal, no DS_Flags bit 7; when it goes away
// (writer deleted, or silent past the 100 ms deadline), bit 7 (0x80) is set and the alert goes
// to caution or above with reason inputs lost. A track quality class in the sample (quality_valid)
// reaches the monitor as TrackQuality and comes back as the class in force on derail_status.
// Every wait is bounded; the file runs in ~15 s.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "../dds/dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/writer.hpp"
#include "derail/linux_port/dds_bridge.hpp"
#include "derail/linux_port/dds_samples.hpp"
#include "monitor_support.hpp"

namespace derail {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;
constexpr std::uint16_t kDdsInputLostFlag = 0x80;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

struct StatusSeen {
  Clock::time_point at;
  dds::DerailmentStatus sample;
};

class DdsMonitor : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::uint32_t id = dds::test::test_domain_id();
    const std::string tag =
        dds::test::test_discovery_tag(::testing::UnitTest::GetInstance()->current_test_info()->name());
    ASSERT_EQ(domain_.open(id, dds::loopback_domain_config_xml(id, tag)), dds::DdsStatus::ok);
    ASSERT_NE(domain_.config_xml().find("127.0.0.1"), std::string::npos);
    ASSERT_EQ(publisher_.open(domain_), dds::DdsStatus::ok);
    ASSERT_EQ(subscriber_.open(domain_), dds::DdsStatus::ok);
    ASSERT_EQ(status_reader_.open(subscriber_), dds::DdsStatus::ok);
    ASSERT_EQ(alert_reader_.open(subscriber_), dds::DdsStatus::ok);
    ASSERT_EQ(input_writer_.open(publisher_), dds::DdsStatus::ok);
    ASSERT_EQ(bridge_.open(domain_), dds::DdsStatus::ok);
    bridge_.start();
    monitor_ = std::make_unique<monitor::CanMonitor>(test::default_settings(), nullptr);
    monitor_thread_ = std::thread([this] { run_monitor(); });
    publisher_thread_ = std::thread([this] { run_publisher(); });
  }

  void TearDown() override {
    publisher_stop_.store(true);
    stop_.store(true);
    if (publisher_thread_.joinable()) publisher_thread_.join();
    if (monitor_thread_.joinable()) monitor_thread_.join();
    bridge_.stop();
  }

  // The 200 Hz side exactly as monitor_command.cpp runs it with --dds and no --can.
  void run_monitor() {
    monitor::TickFrames frames;
    monitor::RuntimeStatus runtime;
    auto next = Clock::now();
    while (!stop_.load()) {
      next += milliseconds(5);
      std::this_thread::sleep_until(next);
      const std::int64_t t = now_ns();
      monitor::InputSample sample;
      while (bridge_.pop_input(sample)) monitor_->receive(sample, t);
      runtime.dds_input_lost = bridge_.input_lost();
      monitor_->set_runtime_status(runtime);
      const monitor::TickReport& r = monitor_->tick(t, frames);
      const linux_port::DdsStamp stamp{static_cast<std::uint32_t>(monitor_->counters().ticks), t};
      linux_port::DdsOutputTick out;
      out.status = linux_port::status_sample(r, stamp);
      out.alert_due = r.alert_due;
      out.alert = linux_port::alert_sample(r, stamp);
      out.health_due = r.health_due;
      out.health = linux_port::health_sample(r, stamp);
      (void)bridge_.push_outputs(out);
    }
  }

  void run_publisher() {
    std::uint32_t n = 0;
    auto next = Clock::now();
    while (!publisher_stop_.load()) {
      next += milliseconds(10);
      std::this_thread::sleep_until(next);
      if (!publishing_.load()) continue;
      dds::TrackInput sample = dds::test::track_input(n++, 80.0);
      if (const int q = quality_.load(); q >= 0) {
        sample.quality_class = static_cast<std::uint8_t>(q);
        sample.quality_valid = true;
      }
      (void)input_writer_.write(sample);
    }
  }

  // Takes status samples for `duration`, or until `stop_when` holds for one.
  template <class Predicate>
  std::vector<StatusSeen> collect(milliseconds duration, Predicate stop_when) {
    std::vector<StatusSeen> seen;
    std::array<dds::DerailmentStatus, 32> batch{};
    const auto end = Clock::now() + duration;
    while (Clock::now() < end) {
      const dds::TakeResult got = status_reader_.take(batch);
      for (std::size_t i = 0; i < got.count; ++i) {
        seen.push_back({Clock::now(), batch[i]});
        if (stop_when(batch[i])) return seen;
      }
      std::this_thread::sleep_for(milliseconds(1));
    }
    return seen;
  }

  static bool healthy(const dds::DerailmentStatus& s) {
    return s.level == derail_ALERT_NORMAL && (s.flags & kDdsInputLostFlag) == 0;
  }

  // Warm-up: the first inputs arrive, the start-up "inputs lost" caution clears after its hold.
  void expect_healthy_at_200_hz() {
    const auto first = collect(milliseconds(8000), healthy);
    ASSERT_FALSE(first.empty());
    ASSERT_TRUE(healthy(first.back().sample)) << "never reached normal without the DDS input-lost flag";
    const auto window = collect(milliseconds(1000), [](const dds::DerailmentStatus&) { return false; });
    // ~200 Hz: 200 samples in 1 s (generous margins for a loaded 2-core machine).
    EXPECT_GE(window.size(), 150U);
    EXPECT_LE(window.size(), 230U);
    for (const StatusSeen& s : window) {
      EXPECT_EQ(s.sample.level, derail_ALERT_NORMAL);
      EXPECT_EQ(s.sample.flags & kDdsInputLostFlag, 0);
      EXPECT_EQ(s.sample.flags & monitor::status_flag::frames_rejected_last_second, 0)
          << "an input sample was rejected";
    }
    EXPECT_GT(bridge_.counters().inputs_taken, 80U);
  }

  // After the publisher went away at t0: flag 0x80 and an inputs-lost alert within `bound`.
  void expect_inputs_lost_within(Clock::time_point t0, milliseconds bound) {
    const auto seen = collect(bound, [](const dds::DerailmentStatus& s) {
      return (s.flags & kDdsInputLostFlag) != 0 && s.level >= derail_ALERT_CAUTION;
    });
    ASSERT_FALSE(seen.empty());
    const StatusSeen& last = seen.back();
    ASSERT_NE(last.sample.flags & kDdsInputLostFlag, 0) << "no DDS input-lost flag within the bound";
    EXPECT_GE(last.sample.level, derail_ALERT_CAUTION);
    const auto latency = std::chrono::duration_cast<milliseconds>(last.at - t0);
    std::printf("input lost reported after %lld ms\n", static_cast<long long>(latency.count()));
    // The alert: caution or above, reason inputs lost (3).
    bool alert_seen = false;
    std::array<dds::DerailmentAlert, 16> alerts{};
    ASSERT_TRUE(dds::test::wait_until(
        [&] {
          const dds::TakeResult got = alert_reader_.take(alerts);
          for (std::size_t i = 0; i < got.count; ++i)
            if (alerts[i].level >= derail_ALERT_CAUTION && alerts[i].reason == derail_REASON_INPUTS_LOST &&
                alerts[i].time_ns >= last.sample.time_ns - 200'000'000)
              alert_seen = true;
          return alert_seen;
        },
        milliseconds(1000)));
    EXPECT_EQ(static_cast<int>(derail_REASON_INPUTS_LOST), 3);
  }

  dds::Domain domain_;
  dds::Participant publisher_, subscriber_;
  dds::Writer<dds::TrackInput> input_writer_;
  dds::Reader<dds::DerailmentStatus> status_reader_;
  dds::Reader<dds::DerailmentAlert> alert_reader_;
  linux_port::DdsBridge bridge_;
  std::unique_ptr<monitor::CanMonitor> monitor_;
  std::thread monitor_thread_, publisher_thread_;
  std::atomic<bool> stop_{false}, publisher_stop_{false}, publishing_{true};
  std::atomic<int> quality_{-1};  // the class the publisher names, -1 none (quality_valid false)
};

TEST_F(DdsMonitor, PublisherDeletedIsInputsLost) {
  expect_healthy_at_200_hz();
  publisher_stop_.store(true);
  publisher_thread_.join();
  input_writer_.close();  // the publisher is gone
  const auto t0 = Clock::now();
  // Deletion is seen at once (no writer); bound = deadline 100 ms + hold margins.
  expect_inputs_lost_within(t0, milliseconds(600));
}

TEST_F(DdsMonitor, PublisherSilentIsInputsLostAfterTheDeadline) {
  expect_healthy_at_200_hz();
  publishing_.store(false);  // the writer stays, but sends nothing: deadline 100 ms
  const auto t0 = Clock::now();
  expect_inputs_lost_within(t0, milliseconds(600));
}

// DDS in, DDS out: the class named in derail_track_input is the class in force on derail_status
// (from the monitor's TrackQualityInForce); a byte that is no class code sets the not-held flag
// (DS_Flags bit 9) and the status says so. The monitor has no map here: only a byte that is no
// class code is an error then.
TEST_F(DdsMonitor, ATrackQualityClassOverDdsIsTheClassInForceOnTheStatus) {
  expect_healthy_at_200_hz();
  const auto before = collect(milliseconds(200), [](const dds::DerailmentStatus&) { return false; });
  ASSERT_FALSE(before.empty());
  EXPECT_FALSE(before.back().sample.track_quality_from_bus);
  EXPECT_EQ(before.back().sample.track_quality, 1);  // the configured german-low
  quality_.store(2);
  const auto high = collect(milliseconds(3000), [](const dds::DerailmentStatus& s) {
    return s.track_quality == 2 && s.track_quality_from_bus;
  });
  ASSERT_FALSE(high.empty());
  EXPECT_EQ(high.back().sample.track_quality, 2) << "german-high never came back on derail_status";
  EXPECT_TRUE(high.back().sample.track_quality_from_bus);
  EXPECT_FALSE(high.back().sample.track_quality_not_held);
  EXPECT_EQ(high.back().sample.flags & monitor::status_flag::track_quality_not_held, 0);
  quality_.store(5);  // between the built-in and the measured codes: no class
  const auto bad = collect(milliseconds(3000), [](const dds::DerailmentStatus& s) {
    return s.track_quality == 5 && (s.flags & monitor::status_flag::track_quality_not_held) != 0;
  });
  ASSERT_FALSE(bad.empty());
  EXPECT_EQ(bad.back().sample.track_quality, 5);
  EXPECT_NE(bad.back().sample.flags & monitor::status_flag::track_quality_not_held, 0);
  EXPECT_TRUE(bad.back().sample.track_quality_not_held);
  EXPECT_GE(bad.back().sample.track_quality_not_held_frames, 1U);
  EXPECT_GE(monitor_->counters().quality_not_held, 1U);
}

}  // namespace
}  // namespace derail
