#pragma once
// The DDS edge of the monitor: a track-input sample as the core's InputSample (km/h and mm
// converted; the core judges ranges and validity as it does for CAN), and a tick's report as the
// status, alert and health samples. No CAN in between: the values are the report's own (no signal
// resolution). No heap.
#include <cstdint>

#include "derail/dds/topic_types.hpp"
#include "derail/monitor/channel_check.hpp"
#include "derail/monitor/input_sample.hpp"
#include "derail/monitor/pair_role.hpp"
#include "derail/monitor/tick_report.hpp"

namespace derail::linux_port {

// The preview and the class only when the sender marks them valid; speed and geometry always, with
// their validity.
monitor::InputSample input_sample(const dds::TrackInput& in);

// Where a DDS output is stamped: the monitor's tick count and time.
struct DdsStamp {
  std::uint32_t sequence_number = 0;
  std::int64_t time_ns = 0;
};

dds::DerailmentStatus status_sample(const monitor::TickReport& r, DdsStamp stamp);
dds::DerailmentAlert alert_sample(const monitor::TickReport& r, DdsStamp stamp);
// The cycle percentiles and the DDS input-lost count are the port's; the rest is the report's.
dds::MonitorHealth health_sample(const monitor::TickReport& r, DdsStamp stamp);

// A paired channel's record and its DDS sample, both ways, every field as it is (DDS has no 10-bit limit).
dds::ChannelCheck check_sample(const monitor::ChannelCheck& record);
monitor::ChannelCheck channel_check(const dds::ChannelCheck& sample);
// The topic the channel of `role` writes its records on (derail_channel_check_a for the master, _b for the checker);
// it reads the other role's.
dds::Topic check_topic(monitor::PairRole role);

}  // namespace derail::linux_port
