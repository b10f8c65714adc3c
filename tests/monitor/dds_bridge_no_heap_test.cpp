// The 200 Hz side of the DDS bridge (pop_input, input_lost, push_outputs) allocates
// nothing, while its I/O thread takes and writes real samples on a loopback domain.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "../dds/dds_test_support.hpp"
#include "derail/dds/writer.hpp"
#include "derail/linux_port/dds_bridge.hpp"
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
    test::AllocGuard guard;
    for (std::uint32_t k = 0; k < 200; ++k) {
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
