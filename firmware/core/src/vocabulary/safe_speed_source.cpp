#include "derail/monitor/safe_speed_source.hpp"

namespace derail::monitor {

std::string_view to_string(SafeSpeedSource source) {
  switch (source) {
    case SafeSpeedSource::current_speed: return "current_speed";
    case SafeSpeedSource::under_train: return "under_train";
    case SafeSpeedSource::transition: return "transition";
    case SafeSpeedSource::ahead: return "ahead";
  }
  return "invalid";
}

std::string_view label(SafeSpeedSource source) {
  switch (source) {
    case SafeSpeedSource::current_speed: return "current speed (no prediction)";
    case SafeSpeedSource::under_train: return "geometry under the train";
    case SafeSpeedSource::transition: return "transition being followed";
    case SafeSpeedSource::ahead: return "geometry ahead";
  }
  return "invalid";
}

}  // namespace derail::monitor
