// A two-channel pair over DDS, in one process on a loopback-only domain, as `derail monitor --dds
// --channel a|b` runs each channel: a derail_track_input publisher at 100 Hz -> two DdsBridges ->
// the master's and the checker's 200 Hz loops (MonitorLoop, real clocks, own threads), each
// channel's records written on its topic and read by the other through the bridges' rings. The
// pair agrees on every tick compared over 2.5 s of inputs (230 km/h, R 1500 m / 150 mm from 1 s:
// the model's state moves every tick). The missing-record limit is 40 periods here: the test
// machine is loaded and the test judges the records, not the scheduler; the longest run of
// periods without the other's record is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "../dds/dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/writer.hpp"
#include "derail/linux_port/cycle_histogram.hpp"
#include "derail/linux_port/dds_bridge.hpp"
#include "derail/linux_port/dds_port.hpp"
#include "derail/linux_port/tick_clock.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/monitor_loop.hpp"
#include "derail/monitor/paired_can_monitor.hpp"

namespace derail {
namespace {

using std::chrono::milliseconds;

monitor::MonitorSettings settings() {
  monitor::MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  return s;
}

dds::TrackInput input(std::uint32_t n) {
  dds::TrackInput in = dds::test::track_input(n, 230.0);
  const bool curve = n >= 100;  // 1 s
  in.curvature_per_m = curve ? 1.0 / 1500.0 : 0.0;
  in.cant_mm = curve ? 150.0 : 0.0;
  return in;
}

// One channel: its bridge, port and loop on its own thread until `stop`.
struct Channel {
  linux_port::DdsBridge bridge;
  std::unique_ptr<linux_port::CycleHistogram> cycle = std::make_unique<linux_port::CycleHistogram>();
  std::uint64_t max_periods_without_record = 0;
  std::thread thread;

  void run(monitor::PairedCanMonitor& core, const std::atomic<bool>& stop) {
    thread = std::thread([this, &core, &stop] {
      linux_port::DdsPort port(bridge, *cycle);
      linux_port::MonotonicTickClock clock(stop, 0);
      monitor::MonitorLoop loop(core, clock, monitor::MonitorLoopPorts{nullptr, &port, {&port, nullptr}});
      std::uint64_t seen = 0, without = 0;
      while (loop.step()) {
        const std::uint64_t now = core.pair_counters().records_received;
        without = now == seen ? without + 1 : 0;
        // Counted from the other's first record: before it the pair has not started.
        if (now > 0) max_periods_without_record = std::max(max_periods_without_record, without);
        seen = now;
      }
    });
  }
};

TEST(DdsPair, TheChannelsExchangeRecordsOnTheirTopicsAndAgreeOnEveryTickOver2p5SecondsOfInputs) {
  const std::uint32_t id = dds::test::test_domain_id();
  dds::Domain domain;
  ASSERT_EQ(domain.open(id, dds::loopback_domain_config_xml(id, dds::test::test_discovery_tag("dds_pair"))),
            dds::DdsStatus::ok);
  dds::Participant publisher;
  ASSERT_EQ(publisher.open(domain), dds::DdsStatus::ok);
  dds::Writer<dds::TrackInput> writer;
  ASSERT_EQ(writer.open(publisher), dds::DdsStatus::ok);
  Channel a, b;
  ASSERT_EQ(a.bridge.open(domain), dds::DdsStatus::ok);
  ASSERT_EQ(a.bridge.open_pair(monitor::PairRole::master), dds::DdsStatus::ok);
  ASSERT_EQ(b.bridge.open(domain), dds::DdsStatus::ok);
  ASSERT_EQ(b.bridge.open_pair(monitor::PairRole::checker), dds::DdsStatus::ok);
  // Both channels must hear every input and every record from the first: matched before anything runs.
  ASSERT_TRUE(dds::test::wait_until(
      [&] {
        return writer.counters().readers_matched == 2 && a.bridge.pair_reader_counters().writers_matched == 1 &&
               b.bridge.pair_reader_counters().writers_matched == 1;
      },
      milliseconds(5000)));

  const monitor::CrossCheckConfig config{.max_missing_periods = 40};
  auto master = std::make_unique<monitor::CanMasterMonitor>(settings(), nullptr, config);
  auto checker = std::make_unique<monitor::CanCheckerMonitor>(settings(), nullptr, config);
  std::atomic<bool> stop{false};
  a.bridge.start();
  b.bridge.start();
  b.run(*checker, stop);  // the checker first: it waits for the master's first record
  a.run(*master, stop);
  std::this_thread::sleep_for(milliseconds(50));
  auto next = std::chrono::steady_clock::now();
  for (std::uint32_t n = 0; n < 250; ++n) {  // 2.5 s at 100 Hz
    ASSERT_EQ(writer.write(input(n)), dds::DdsStatus::ok);
    next += milliseconds(10);
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(milliseconds(100));
  stop.store(true);
  a.thread.join();
  b.thread.join();
  std::this_thread::sleep_for(milliseconds(50));  // the last records, written at the stop, read
  a.bridge.stop();
  b.bridge.stop();

  const monitor::PairVerdict& va = master->verdict();
  const monitor::PairVerdict& vb = checker->verdict();
  const linux_port::DdsBridgeCounters ca = a.bridge.counters();
  const linux_port::DdsBridgeCounters cb = b.bridge.counters();
  std::printf(
      "master: %llu ticks, %llu agreed, %llu records received, %llu sent; checker: %llu agreed, %llu received, %llu "
      "sent; records written a %llu b %llu, read a %llu b %llu, dropped a %llu b %llu; longest run of periods "
      "without the other's record: master %llu, checker %llu\n",
      static_cast<unsigned long long>(master->counters().ticks), static_cast<unsigned long long>(va.agreed_ticks),
      static_cast<unsigned long long>(master->pair_counters().records_received),
      static_cast<unsigned long long>(master->pair_counters().records_sent),
      static_cast<unsigned long long>(vb.agreed_ticks),
      static_cast<unsigned long long>(checker->pair_counters().records_received),
      static_cast<unsigned long long>(checker->pair_counters().records_sent),
      static_cast<unsigned long long>(ca.records_written), static_cast<unsigned long long>(cb.records_written),
      static_cast<unsigned long long>(ca.records_read), static_cast<unsigned long long>(cb.records_read),
      static_cast<unsigned long long>(ca.records_dropped), static_cast<unsigned long long>(cb.records_dropped),
      static_cast<unsigned long long>(a.max_periods_without_record),
      static_cast<unsigned long long>(b.max_periods_without_record));
  EXPECT_FALSE(va.failed()) << monitor::to_string(va.cause) << " at tick " << va.tick;
  EXPECT_FALSE(vb.failed()) << monitor::to_string(vb.cause) << " at tick " << vb.tick;
  // 2 s of ticks compared by each channel, and the inputs reached both (all 250 samples).
  EXPECT_GE(va.agreed_ticks, 400U);
  EXPECT_GE(vb.agreed_ticks, 400U);
  EXPECT_EQ(ca.inputs_taken, 250U);
  EXPECT_EQ(cb.inputs_taken, 250U);
  EXPECT_EQ(master->counters().inputs_received, checker->counters().inputs_received);
  // Every record sent went out on DDS and came in on the other side; none fell off a ring.
  EXPECT_EQ(ca.records_written, master->pair_counters().records_sent);
  EXPECT_EQ(cb.records_written, checker->pair_counters().records_sent);
  EXPECT_EQ(cb.records_read, ca.records_written);
  EXPECT_EQ(ca.records_read, cb.records_written);
  EXPECT_EQ(ca.records_dropped + cb.records_dropped + ca.record_write_failures + cb.record_write_failures, 0U);
  // The loops stopped together: at most the records of the last few periods were not taken in.
  EXPECT_LE(cb.records_read - checker->pair_counters().records_received, 3U);
  EXPECT_LE(ca.records_read - master->pair_counters().records_received, 3U);
}

}  // namespace
}  // namespace derail
