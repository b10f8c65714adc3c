#pragma once
// The CAN edge of the outputs: the frames of one tick, made from its report. Status, wheels, axle
// forces and criteria every tick; the alert (with the advisory) and the health when the report says
// they are due; the limits in force and the track quality class in force at the first tick, every
// second and whenever they change as the bus shows them (at the signals' resolution). Owns each
// message's alive counter. No heap, no exceptions.
#include <array>
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/messages.hpp"
#include "derail/monitor/output_frames.hpp"
#include "derail/monitor/tick_report.hpp"

namespace derail::monitor {

// Output frames of one tick: status, wheels A/B, axle forces, criteria A/B, and possibly alert,
// health, limits and the track quality class in force; a paired channel's master adds its record
// (three frames), a checker sends only records (up to four ticks' in one period: 12 frames).
struct TickFrames {
  std::array<can::CanFrame, OutputFrames::kStatusFrames + 4 + 3> frame{};
  int count = 0;
};

class CanOutputSchedule {
 public:
  // The frames of the tick `r` reports (at r.time_ns), written to `out`.
  void frames(const TickReport& r, TickFrames& out);

 private:
  void add_status(const TickReport& r, TickFrames& out);
  void add_alert(const TickReport& r, TickFrames& out);
  void add_health(const TickReport& r, TickFrames& out);
  void add_limits(const TickReport& r, TickFrames& out);
  void add_quality(const TickReport& r, TickFrames& out);

  OutputFrames outputs_;
  std::int64_t last_limits_ns_ = -1;
  can::CanFrame last_limits_shown_{};  // the last limits sent, encoded with counter 0
  std::int64_t last_quality_ns_ = -1;
  can::TrackQualityInForce last_quality_shown_{};  // the last one sent (its counter 0)
};

}  // namespace derail::monitor
