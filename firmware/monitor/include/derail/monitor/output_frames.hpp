#pragma once
// The monitor's CAN outputs (frame set of io/derail.dbc): status, per-wheel, axle and criteria
// frames every tick, the alert on every level change and at 10 Hz, health at 1 Hz, the limits and
// the track quality class in force at 1 Hz and on change (the caller decides when). The caller fills the frame set's
// own message structs; this owns each message's alive counter (the `counter` member given is replaced) and encodes. No
// heap, no exceptions.
#include <array>
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/messages.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::monitor {

// Wheel index 0..7 as DS_Wheel / DA_Wheel carry it; -1 (none) and anything else as "none".
constexpr std::uint8_t wheel_code(int wheel) {
  return wheel >= 0 && wheel < model::kWheels ? static_cast<std::uint8_t>(wheel) : can::kNoWheel;
}

// The one frame a monitor that refuses to start sends instead of ticking (a map or a configuration
// it cannot take): MonitorHealth with MH_Fault set, alive counter 0, nothing else.
can::CanFrame start_up_fault_frame(MonitorFault fault);

class OutputFrames {
 public:
  // DerailmentStatus, DerailmentWheelsA (wheels 1L..2R), DerailmentWheelsB (3L..4R), AxleForces,
  // DerailmentCriteriaA, DerailmentCriteriaB.
  static constexpr int kStatusFrames = 6;
  std::array<can::CanFrame, kStatusFrames> status(can::DerailmentStatus status,
                                                  const std::array<double, model::kWheels>& dq,
                                                  const std::array<double, model::kWheelsets>& sum_y_kN,
                                                  can::DerailmentCriteriaA criteria_a,
                                                  can::DerailmentCriteriaB criteria_b);
  can::CanFrame alert(can::DerailmentAlert alert);
  can::CanFrame health(can::MonitorHealth health);
  can::CanFrame limits(can::DerailmentLimits limits);
  can::CanFrame quality(can::TrackQualityInForce quality);

 private:
  enum Message : unsigned {
    kStatus,
    kWheelsA,
    kWheelsB,
    kAxles,
    kCriteriaA,
    kCriteriaB,
    kAlert,
    kHealth,
    kLimits,
    kQuality,
    kMessages
  };
  std::array<std::uint8_t, kMessages> counters_{};  // per message, +1 mod 16 per transmission
  std::uint8_t next(Message message);
};

}  // namespace derail::monitor
