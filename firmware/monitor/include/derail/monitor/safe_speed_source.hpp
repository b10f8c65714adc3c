#pragma once
// Which geometry limits the driver advisory's safe speed (the lowest of the safe speeds for the
// geometry under each wheelset, through the transition being followed, and for the previewed one).
#include <array>
#include <cstdint>
#include <string_view>

namespace derail::monitor {

enum class SafeSpeedSource : std::uint8_t {
  current_speed = 0,  // no curving map (prediction off): the safe speed is the current speed
  under_train = 1,    // the geometry under one of the wheelsets now
  transition = 2,     // the transition the track follower is going through, up to its end
  ahead = 3,          // the previewed geometry ahead
};
inline constexpr std::array<SafeSpeedSource, 4> kSafeSpeedSources{
    SafeSpeedSource::current_speed, SafeSpeedSource::under_train, SafeSpeedSource::transition, SafeSpeedSource::ahead};

std::string_view to_string(SafeSpeedSource source);
std::string_view label(SafeSpeedSource source);

}  // namespace derail::monitor
