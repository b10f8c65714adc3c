#pragma once
// Explicit QoS per topic, applied on both the writer and the reader side (a reader's request is
// compatible with a writer's offer when the offer is at least as strong: reliable >= best
// effort, transient-local >= volatile, offered deadline and lease <= requested).
//
// Defaults, and why:
//  topic                   reliability durability      history deadline  liveliness lease
//  derail_track_input      reliable    volatile        last 8  100 ms    automatic 1 s
//  derail_status           reliable    volatile        last 4  50 ms     automatic 1 s
//  derail_alert            reliable    transient-local last 8  none      automatic 1 s
//  derail_health           reliable    volatile        last 1  2 s       automatic 1 s
//  derail_channel_check_a  reliable    volatile        last 8  50 ms     automatic 1 s
//  derail_channel_check_b  reliable    volatile        last 8  50 ms     automatic 1 s
// - The one input topic carries speed, geometry and preview together, so its deadline is the
//   tightest staleness limit of the monitor (docs/criteria.md, "Staleness and trust"), the speed's 100 ms (geometry's
//   500 ms is looser and thus covered): a missed deadline is an input-lost event. Volatile: an input sample is stale by
//   the time a (re)starting monitor would get it from a writer's history.
// - Depth 8 on the input covers 40 ms of 200 Hz samples between two drains of the I/O thread.
// - Alerts are transient-local so a (re)starting peer gets the latest at once.
// - Outputs offer a deadline (status 10 ticks, health twice its 1 Hz period) so subscribers
//   can detect a stalled monitor; alerts are event-driven, hence no deadline.
// - A paired channel's records (one every 5 ms tick): depth 8 is 40 ms between two drains, as the input's; the
//   deadline of 10 ticks lets a subscriber see a stalled channel (the pair itself judges missing records by its own
//   periods, cross_check.hpp). Volatile: a restarted channel starts again at tick 0 and wants no old records.
// - Automatic liveliness with a 1 s lease: a writer whose process dies is reported lost within
//   about a second; a writer deleted cleanly is reported at once.
#include <chrono>
#include <cstdint>

#include "derail/dds/topic_types.hpp"

namespace derail::dds {

enum class Reliability : std::uint8_t { best_effort, reliable };
enum class Durability : std::uint8_t { volatile_kind, transient_local };

struct TopicQos {
  Reliability reliability = Reliability::reliable;
  Durability durability = Durability::volatile_kind;
  std::int32_t history_depth = 1;                // KEEP_LAST
  std::chrono::nanoseconds deadline{0};          // 0 = none (infinite)
  std::chrono::nanoseconds liveliness_lease{0};  // AUTOMATIC liveliness; 0 = infinite
  // How long a reliable write may wait for room in the writer history; short, because the
  // writing thread must stay responsive (KEEP_LAST normally never blocks).
  std::chrono::nanoseconds max_blocking{std::chrono::milliseconds(1)};

  friend bool operator==(const TopicQos&, const TopicQos&) = default;
};

TopicQos default_topic_qos(Topic topic);

}  // namespace derail::dds
