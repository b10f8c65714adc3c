#pragma once
// The monitor core's vocabulary as the DDS samples carry it (the IDL's enums, same numbering:
// checked at compile time in can_conversion.cpp).
#include "derail/dds/topic_types.hpp"
#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/safe_speed_source.hpp"

namespace derail::dds {

derail_AlertLevel to_dds(monitor::AlertLevel level);
derail_AlertReason to_dds(monitor::AlertReason reason);
derail_SafeSpeedSource to_dds(monitor::SafeSpeedSource source);

}  // namespace derail::dds
