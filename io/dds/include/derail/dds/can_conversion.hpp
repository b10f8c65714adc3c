#pragma once
// Between the CAN typed messages (derail::can, io/can) and the DDS samples, so the monitor
// treats both input sources alike and publishes the same outputs on both. Same physical units
// on both sides; the 4-bit CAN alive counter maps to the low bits of sequence_number.
//
// The DDS input is one TrackInput sample (topic derail_track_input); on CAN the same content is
// four messages, VehicleMotion 0x110, TrackGeometry 0x120, TrackPreview 0x121 and TrackQuality 0x122.
//
// DDS inputs carry doubles, so a sender can put anything in them: an input is accepted only
// when every value is finite and within its CAN signal's DBC range (the same acceptance as a
// CAN frame), else signal_out_of_range and the output is left untouched.
#include <cstdint>

#include "derail/can/messages.hpp"
#include "derail/can/reject_reason.hpp"
#include "derail/dds/topic_types.hpp"

namespace derail::dds {

// The CAN input messages one TrackInput carries. The motion and geometry validity travel in their
// messages (VM_Valid, TG_Valid); CAN 0x121 and 0x122 have no validity bit, so the preview's and
// the track quality's are kept beside them: false = none known (a gateway: none received yet).
struct CanInputMessages {
  can::VehicleMotion motion;
  can::TrackGeometry geometry;
  can::TrackPreview preview;
  bool preview_valid = false;
  can::TrackQuality quality;
  bool quality_valid = false;

  friend bool operator==(const CanInputMessages&, const CanInputMessages&) = default;
};

// Input, DDS -> CAN typed (what the monitor consumes). All or nothing: one value out of range
// (valid or not) rejects the whole sample and leaves `out` untouched, never a partial update.
// Every message's counter is the low 4 bits of sequence_number.
can::RejectReason to_can(const TrackInput& in, CanInputMessages& out);

// Where a DDS input is stamped by its sender: its own sequence and measurement time.
struct InputStamp {
  std::uint32_t sequence_number = 0;
  std::int64_t time_ns = 0;
};

// Input, CAN typed -> DDS (a gateway, tests): one TrackInput from the messages. The CAN
// counters are not carried (sequence_number comes from the stamp).
TrackInput to_dds(const CanInputMessages& in, InputStamp stamp);

// Where a DDS output is stamped: the monitor's tick count and time.
struct OutputStamp {
  std::uint32_t sequence_number = 0;
  std::int64_t time_ns = 0;
};

// The CAN messages one DDS status sample carries: 0x210..0x215 of one tick and the latest 0x231
// and 0x232.
struct CanStatusMessages {
  can::DerailmentStatus status;
  can::DerailmentWheelsA wheels_a;
  can::DerailmentWheelsB wheels_b;
  can::AxleForces axles;
  can::DerailmentCriteriaA criteria_a;
  can::DerailmentCriteriaB criteria_b;
  can::DerailmentLimits limits;
  can::TrackQualityInForce quality;
};

// Outputs, CAN typed -> DDS (what the monitor publishes). DDS status = CAN 0x210..0x215 + 0x231 + 0x232.
DerailmentStatus to_dds(const CanStatusMessages& status, OutputStamp stamp);
DerailmentAlert to_dds(const can::DerailmentAlert& alert, OutputStamp stamp);

// The health figures DDS carries beyond CAN 0x230.
struct HealthExtras {
  std::uint32_t cycle_p50_us = 0;
  std::uint32_t cycle_p99_us = 0;
  std::uint32_t dds_input_lost = 0;
};
MonitorHealth to_dds(const can::MonitorHealth& health, HealthExtras extras, OutputStamp stamp);

// Outputs, DDS -> CAN typed (a subscriber that re-emits on CAN, tests).
CanStatusMessages to_can(const DerailmentStatus& in);
can::DerailmentAlert to_can(const DerailmentAlert& in);
can::MonitorHealth to_can(const MonitorHealth& in);

}  // namespace derail::dds
