// Names for the enums of derail::dds, for logs and test messages: tables indexed by the value
// (each enum numbers its values from 0 without gaps; the checks below keep each table as long as
// its enum).
#include <array>
#include <cstddef>

#include "derail/dds/dds_status.hpp"
#include "derail/dds/reader_counters.hpp"
#include "derail/dds/topic_types.hpp"

namespace derail::dds {
namespace {

template <class Enum, std::size_t N>
constexpr std::string_view name_in(const std::array<std::string_view, N>& table, Enum value,
                                   std::string_view beyond = "unknown") {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? table[i] : beyond;
}

constexpr auto kStatusNames = std::to_array<std::string_view>(
    {"ok", "config_file_unreadable", "config_file_empty", "domain_create_failed", "domain_already_exists",
     "participant_create_failed", "topic_create_failed", "reader_create_failed", "writer_create_failed", "not_open",
     "write_failed", "take_failed", "security_file_refused"});
static_assert(kStatusNames.size() == static_cast<std::size_t>(DdsStatus::security_file_refused) + 1);

constexpr auto kInputStateNames = std::to_array<std::string_view>(
    {"ok", "waiting_for_first_sample", "no_writer", "incompatible_qos", "deadline_missed"});
static_assert(kInputStateNames.size() == static_cast<std::size_t>(InputState::deadline_missed) + 1);

constexpr auto kTopicNames =
    std::to_array<std::string_view>({"derail_track_input", "derail_status", "derail_alert", "derail_health",
                                     "derail_channel_check_a", "derail_channel_check_b"});
static_assert(kTopicNames.size() == kTopicCount);
// ROS 2 topic "/derail/status" is DDS topic "rt/derail/status" (the "rt/" of ROS topics).
constexpr auto kRos2TopicNames =
    std::to_array<std::string_view>({"rt/derail/track_input", "rt/derail/status", "rt/derail/alert", "rt/derail/health",
                                     "rt/derail/channel_check_a", "rt/derail/channel_check_b"});
static_assert(kRos2TopicNames.size() == kTopicCount);

}  // namespace

std::string_view to_string(DdsStatus status) { return name_in(kStatusNames, status); }
std::string_view to_string(InputState state) { return name_in(kInputStateNames, state); }
std::string_view topic_name(Topic topic, Naming naming) {
  return naming == Naming::ros2 ? name_in(kRos2TopicNames, topic, "rt/derail/unknown")
                                : name_in(kTopicNames, topic, "derail_unknown");
}

}  // namespace derail::dds
