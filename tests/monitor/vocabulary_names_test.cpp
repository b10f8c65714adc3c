// The core's vocabulary (alert level and reason, monitor fault, safe-speed source): each value's
// identifier distinct and read back by its parser, and a value beyond the table named "invalid".
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string_view>

#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/monitor_fault.hpp"
#include "derail/monitor/safe_speed_source.hpp"

namespace derail::monitor {
namespace {

TEST(VocabularyNames, EveryAlertLevelAndReasonParsesBackFromItsIdentifier) {
  for (AlertLevel l : kAlertLevels) EXPECT_EQ(alert_level_from_string(to_string(l)), l) << to_string(l);
  std::set<std::string_view> reasons;
  for (AlertReason r : kAlertReasons) {
    EXPECT_EQ(alert_reason_from_string(to_string(r)), r) << to_string(r);
    reasons.insert(to_string(r));
  }
  EXPECT_EQ(reasons.size(), kAlertReasons.size());
  // A label is for the driver, not an identifier: no parser reads it.
  EXPECT_EQ(alert_reason_from_string(label(AlertReason::dq_now)), std::nullopt);
  EXPECT_EQ(alert_reason_from_string("invalid"), std::nullopt);
}

TEST(VocabularyNames, MonitorFaultsAreNamedByTheirIdentifiers) {
  EXPECT_EQ(to_string(MonitorFault::none), "none");
  EXPECT_EQ(to_string(MonitorFault::curving_map_rejected), "curving_map_rejected");
  EXPECT_EQ(to_string(MonitorFault::configuration_rejected), "configuration_rejected");
  EXPECT_EQ(to_string(MonitorFault::channel_disagreement), "channel_disagreement");
  EXPECT_EQ(to_string(MonitorFault::tick_deadline_missed), "tick_deadline_missed");
  EXPECT_EQ(to_string(static_cast<MonitorFault>(5)), "invalid");
}

TEST(VocabularyNames, SafeSpeedSourcesAreNamedByTheirIdentifiers) {
  const std::string_view names[] = {"current_speed", "under_train", "transition", "ahead"};
  for (std::size_t i = 0; i < kSafeSpeedSources.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kSafeSpeedSources[i]), i);
    EXPECT_EQ(to_string(kSafeSpeedSources[i]), names[i]);
  }
  EXPECT_EQ(to_string(static_cast<SafeSpeedSource>(kSafeSpeedSources.size())), "invalid");
}

TEST(VocabularyNames, AValueBeyondTheTableIsInvalid) {
  EXPECT_EQ(to_string(static_cast<AlertLevel>(4)), "invalid");
  EXPECT_EQ(to_string(static_cast<AlertReason>(kAlertReasons.size())), "invalid");
  EXPECT_EQ(label(static_cast<AlertReason>(255)), "invalid");
}

}  // namespace
}  // namespace derail::monitor
