// SpscRing never allocates; and a measurement of what dds_write / dds_take allocate on this
// Cyclone version (the reason they are kept off the 200 Hz thread).
#include <dds/dds.h>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>

#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/writer.hpp"
#include "derail/ring/spsc_ring.hpp"
#include "support/alloc_guard.hpp"

namespace derail::dds {
namespace {

TEST(DdsNoHeap, SpscRingPushPopDoNotAllocate) {
  static ring::SpscRing<DerailmentStatus, 64> ring;  // constructed before the guard
  DerailmentStatus sample{};
  derail::test::AllocGuard guard;
  for (std::uint32_t i = 0; i < 1000; ++i) {
    sample.sequence_number = i;
    ring.try_push(sample);
    ring.try_push(sample);
    DerailmentStatus out{};
    ring.try_pop(out);
    ring.pop_latest(out);
  }
  EXPECT_EQ(guard.allocations(), 0U);
}

// The measurement below means something only if the guard sees allocations made inside libddsc.
TEST(DdsNoHeap, GuardSeesCycloneAllocations) {
  derail::test::AllocGuard guard;
  dds_qos_t* qos = dds_create_qos();
  dds_delete_qos(qos);
  EXPECT_GT(guard.allocations(), 0U);
}

TEST(DdsNoHeap, MeasureWriteAndTakeAllocations) {
  const std::uint32_t id = test::test_domain_id();
  Domain domain;
  ASSERT_EQ(domain.open(id, loopback_domain_config_xml(id, test::test_discovery_tag("noheap"))), DdsStatus::ok);
  Participant publisher;
  Participant subscriber;
  ASSERT_EQ(publisher.open(domain), DdsStatus::ok);
  ASSERT_EQ(subscriber.open(domain), DdsStatus::ok);
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher), DdsStatus::ok);
  ASSERT_TRUE(
      test::wait_until([&] { return writer.counters().readers_matched == 1; }, std::chrono::milliseconds(5000)));
  std::array<TrackInput, 8> out{};
  // Warm up (first write/take may set up instances).
  for (std::uint32_t i = 0; i < 10; ++i) writer.write(test::track_input(i));
  test::wait_until([&] { return reader.take(out).count == 0 && reader.counters().samples_taken >= 8; },
                   std::chrono::milliseconds(2000));

  std::size_t write_allocations = 0;
  std::size_t take_allocations = 0;
  std::size_t taken = 0;
  constexpr int kRounds = 100;
  for (std::uint32_t i = 0; i < kRounds; ++i) {
    {
      derail::test::AllocGuard guard;
      writer.write(test::track_input(i));
      write_allocations += guard.allocations();
    }
    // Same-process delivery is synchronous; wait anyway so every take has a sample.
    std::size_t got = 0;
    test::wait_until(
        [&] {
          derail::test::AllocGuard guard;
          got = reader.take(out).count;
          take_allocations += guard.allocations();
          return got > 0;
        },
        std::chrono::milliseconds(1000));
    taken += got;
  }
  EXPECT_EQ(taken, static_cast<std::size_t>(kRounds));
  // A measurement, not a requirement: it says whether the 200 Hz thread could call these.
  std::printf("allocations per dds_write: %.2f, per dds_take: %.2f (same-process delivery)\n",
              static_cast<double>(write_allocations) / kRounds, static_cast<double>(take_allocations) / kRounds);
  RecordProperty("allocations_per_write_x100", static_cast<int>(write_allocations));
  RecordProperty("allocations_per_take_x100", static_cast<int>(take_allocations));
}

}  // namespace
}  // namespace derail::dds
