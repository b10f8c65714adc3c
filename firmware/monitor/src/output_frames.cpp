#include "derail/monitor/output_frames.hpp"

#include "derail/can/message_codec.hpp"

namespace derail::monitor {

std::uint8_t OutputFrames::next(Message message) {
  std::uint8_t& c = counters_[message];
  const std::uint8_t v = c;
  c = static_cast<std::uint8_t>((c + 1U) % 16U);
  return v;
}

std::array<can::CanFrame, OutputFrames::kStatusFrames> OutputFrames::status(
    can::DerailmentStatus s, const std::array<double, model::kWheels>& dq,
    const std::array<double, model::kWheelsets>& sum_y_kN, can::DerailmentCriteriaA ca, can::DerailmentCriteriaB cb) {
  s.counter = next(kStatus);
  can::DerailmentWheelsA a;
  can::DerailmentWheelsB b;
  for (unsigned i = 0; i < 4; ++i) {
    a.dq[i] = dq[i];
    b.dq[i] = dq[4 + i];
  }
  a.counter = next(kWheelsA);
  b.counter = next(kWheelsB);
  can::AxleForces f;
  f.sum_y_kN = sum_y_kN;
  f.counter = next(kAxles);
  ca.counter = next(kCriteriaA);
  cb.counter = next(kCriteriaB);
  // Out-of-range values (a Y/Q beyond the signal's range) are clamped by the codec: the frame is
  // still sent, saturated, rather than dropped.
  return {can::encode(s).frame, can::encode(a).frame,  can::encode(b).frame,
          can::encode(f).frame, can::encode(ca).frame, can::encode(cb).frame};
}

can::CanFrame OutputFrames::limits(can::DerailmentLimits m) {
  m.counter = next(kLimits);
  return can::encode(m).frame;
}

can::CanFrame OutputFrames::quality(can::TrackQualityInForce m) {
  m.counter = next(kQuality);
  return can::encode(m).frame;
}

can::CanFrame OutputFrames::alert(can::DerailmentAlert m) {
  m.counter = next(kAlert);
  return can::encode(m).frame;
}

can::CanFrame start_up_fault_frame(MonitorFault fault) {
  can::MonitorHealth m;
  m.fault = fault;
  return OutputFrames{}.health(m);
}

can::CanFrame OutputFrames::health(can::MonitorHealth m) {
  m.counter = next(kHealth);
  return can::encode(m).frame;
}

}  // namespace derail::monitor
