// The 200 Hz side of the DDS bridge (pop_input, input_lost, push_outputs) allocates
// nothing, while its I/O thread takes and writes real samples on a loopback domain; nor does the
// whole loop of a paired channel on DDS (its records in and out through the bridge's rings).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "../dds/dds_test_support.hpp"
#include "derail/dds/writer.hpp"
#include "derail/linux_port/cycle_histogram.hpp"
#include "derail/linux_port/dds_bridge.hpp"
#include "derail/linux_port/dds_port.hpp"
#include "derail/linux_port/tick_clock.hpp"
#include "derail/monitor/monitor_loop.hpp"
#include "derail/monitor/paired_can_monitor.hpp"
#include "monitor_support.hpp"
#include "support/alloc_guard.hpp"

using namespace derail;

TEST(DdsBridgeNoHeap, RingSideAllocatesNothing) {
  const std::uint32_t id = dds::test::test_domain_id();
  dds::Domain domain;
  ASSERT_EQ(domain.open(id, dds::loopback_domain_config_xml(id, dds::test::test_discovery_tag("bridge_no_heap"))),
            dds::DdsStatus::ok);
  dds::Participant publisher;
  ASSERT_EQ(publisher.open(domain), dds::DdsStatus::ok);
  dds::Writer<dds::TrackInput> writer;
  ASSERT_EQ(writer.open(publisher), dds::DdsStatus::ok);
  linux_port::DdsBridge bridge;
  ASSERT_EQ(bridge.open(domain), dds::DdsStatus::ok);
  bridge.start();
  std::atomic<bool> stop{false};
  std::thread pub([&] {
    std::uint32_t n = 0;
    while (!stop.load()) {
      (void)writer.write(dds::test::track_input(n++));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  ASSERT_TRUE(
      dds::test::wait_until([&] { return bridge.counters().inputs_taken > 0; }, std::chrono::milliseconds(5000)));

  linux_port::DdsOutputTick out;
  out.alert_due = true;
  out.health_due = true;
  std::size_t popped = 0, pushed = 0, lost = 0, allocations = 0;
  {
    // At least 200 rounds and until 100 inputs came through, within 10 s: the publisher's 100 Hz
    // is a sleep of 10 ms, which a loaded machine stretches (200 rounds of 5 ms saw fewer than 100).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    test::AllocGuard guard;
    for (std::uint32_t k = 0; (k < 200 || popped <= 100) && std::chrono::steady_clock::now() < give_up; ++k) {
      monitor::InputSample sample;
      while (bridge.pop_input(sample)) ++popped;
      if (bridge.input_lost()) ++lost;
      out.status.sequence_number = k;
      out.status.dq_max = 0.001 * k;
      if (bridge.push_outputs(out)) ++pushed;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    allocations = guard.allocations();
  }
  stop.store(true);
  pub.join();
  bridge.stop();
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(popped, 100U);
  EXPECT_GT(pushed, 150U);
  (void)lost;
}

namespace {

struct PairedLoopRun {
  std::size_t allocations = 0;
  std::uint64_t ticks = 0;
};

// A paired channel's loop exactly as `derail monitor --dds --channel` runs it, 1.5 s, every step
// under the guard (MonitorLoop, DdsPort, the core: the records' way in and out included).
PairedLoopRun run_paired_loop(monitor::PairedCanMonitor& core, linux_port::DdsBridge& bridge) {
  linux_port::CycleHistogram* cycle = new linux_port::CycleHistogram();  // 80 kB: before the guard
  std::atomic<bool> stop{false};
  linux_port::DdsPort port(bridge, *cycle);
  linux_port::MonotonicTickClock clock(stop, 1'500'000'000);
  monitor::MonitorLoop loop(core, clock, monitor::MonitorLoopPorts{nullptr, &port, {&port, nullptr}});
  PairedLoopRun run;
  {
    test::AllocGuard guard;
    while (loop.step()) {
      cycle->add_ns(loop.last_cycle_ns());
      ++run.ticks;
    }
    run.allocations = guard.allocations();
  }
  delete cycle;
  return run;
}

}  // namespace

TEST(DdsBridgeNoHeap, APairedChannelsLoopWithItsRecordsOnDdsAllocatesNothing) {
  const std::uint32_t id = dds::test::test_domain_id();
  dds::Domain domain;
  ASSERT_EQ(domain.open(id, dds::loopback_domain_config_xml(id, dds::test::test_discovery_tag("pair_no_heap"))),
            dds::DdsStatus::ok);
  dds::Participant publisher;
  ASSERT_EQ(publisher.open(domain), dds::DdsStatus::ok);
  dds::Writer<dds::TrackInput> writer;
  ASSERT_EQ(writer.open(publisher), dds::DdsStatus::ok);
  linux_port::DdsBridge a, b;
  ASSERT_EQ(a.open(domain), dds::DdsStatus::ok);
  ASSERT_EQ(a.open_pair(monitor::PairRole::master), dds::DdsStatus::ok);
  ASSERT_EQ(b.open(domain), dds::DdsStatus::ok);
  ASSERT_EQ(b.open_pair(monitor::PairRole::checker), dds::DdsStatus::ok);
  ASSERT_TRUE(dds::test::wait_until(
      [&] {
        return writer.counters().readers_matched == 2 && a.pair_reader_counters().writers_matched == 1 &&
               b.pair_reader_counters().writers_matched == 1;
      },
      std::chrono::milliseconds(5000)));
  const monitor::CrossCheckConfig config{.max_missing_periods = 40};  // a loaded test machine
  auto master = std::make_unique<monitor::CanMasterMonitor>(test::default_settings(), nullptr, config);
  auto checker = std::make_unique<monitor::CanCheckerMonitor>(test::default_settings(), nullptr, config);
  a.start();
  b.start();
  PairedLoopRun ra, rb;
  std::thread tb([&] { rb = run_paired_loop(*checker, b); });
  std::thread ta([&] { ra = run_paired_loop(*master, a); });
  std::atomic<bool> stop{false};
  std::thread pub([&] {
    std::uint32_t n = 0;
    while (!stop.load()) {
      (void)writer.write(dds::test::track_input(n++, 160.0));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  ta.join();
  tb.join();
  stop.store(true);
  pub.join();
  a.stop();
  b.stop();
  EXPECT_EQ(ra.allocations, 0U);
  EXPECT_EQ(rb.allocations, 0U);
  // The guard watched real work: ticks run, records exchanged both ways, inputs consumed.
  EXPECT_GT(ra.ticks, 200U);
  EXPECT_GT(master->pair_counters().records_received, 200U);
  EXPECT_GT(checker->pair_counters().records_received, 200U);
  EXPECT_GT(master->counters().inputs_received, 100U);
  EXPECT_FALSE(checker->verdict().failed()) << monitor::to_string(checker->verdict().cause);
}
