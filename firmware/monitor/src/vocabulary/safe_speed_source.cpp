#include "derail/monitor/safe_speed_source.hpp"

#include "names.hpp"

namespace derail::monitor {
namespace {

constexpr std::array<std::string_view, kSafeSpeedSources.size()> kNames{"current_speed", "under_train", "transition",
                                                                        "ahead"};
// The value table of DA_SafeSpeedSource in io/derail.dbc.
constexpr std::array<std::string_view, kSafeSpeedSources.size()> kLabels{
    "current speed (no prediction)", "geometry under the train", "transition being followed", "geometry ahead"};

}  // namespace

std::string_view to_string(SafeSpeedSource source) { return names::of(kNames, source); }
std::string_view label(SafeSpeedSource source) { return names::of(kLabels, source); }

}  // namespace derail::monitor
