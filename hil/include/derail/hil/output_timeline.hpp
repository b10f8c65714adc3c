#pragma once
// The monitor's output frames decoded into timelines in scenario time (0 = the first input
// frame): one sample per DerailmentStatus, DerailmentAlert and MonitorHealth. Frames that fail the E2E or
// range checks are counted, not used (the alive counter is not checked: a recorder may miss
// frames, and that is not the monitor's fault).
#include <cstdint>
#include <optional>
#include <vector>

#include "derail/can/messages.hpp"
#include "derail/candump/logged_frame.hpp"

namespace derail::hil {

// One decoded output frame and when it came.
template <class Msg>
struct TimedMessage {
  double t_s = 0.0;
  std::int64_t time_ns = 0;  // in the log's time base
  Msg message;
};

using StatusSample = TimedMessage<can::DerailmentStatus>;
using AlertSample = TimedMessage<can::DerailmentAlert>;
using CriteriaSample = TimedMessage<can::DerailmentCriteriaA>;
using HealthSample = TimedMessage<can::MonitorHealth>;

struct OutputTimeline {
  std::vector<StatusSample> status;
  std::vector<AlertSample> alerts;
  std::vector<HealthSample> health;      // 1 Hz: the overrun counter (expect.period)
  std::vector<CriteriaSample> criteria;  // DerailmentCriteriaA, every tick (expect.criterion)
  std::uint64_t rejected_frames = 0;     // status, alert, health and criteria frames that failed decoding
  std::uint64_t other_frames = 0;        // wheels, axle forces and anything else
};

OutputTimeline decode_outputs(const std::vector<candump::LoggedFrame>& output, std::int64_t origin_ns);

}  // namespace derail::hil
