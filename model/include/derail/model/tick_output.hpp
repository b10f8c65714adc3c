#pragma once
// Everything one tick of the model produces.
#include <array>

#include "derail/model/model_status.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::model {

struct WheelOutput {
  // Y: lateral force of the rail on the wheel, positive toward the track centre line (the
  // flange-loading direction of that wheel). Includes creep, the tread normal force's lateral
  // component and the flange force.
  double Y_N = 0.0;
  double Q_N = 0.0;        // vertical force of the rail on the wheel, >= 0
  double dq = 0.0;         // Y/Q; 0 and meaningless when lifted (check `lifted`)
  double unloading = 0.0;  // (Q_static - Q) / Q_static: 1 at lift, 0.9 at the FRA 10 % limit
  // The contact angle of the wheel's steepest loaded patch (profile contact: the flange's when it
  // flanges; conical: the cone's, atan(lambda), the flange spring having none). 0 when lifted.
  double contact_angle_rad = 0.0;
  bool lifted = false;  // Q <= 0: Y/Q not defined
  bool flange_contact = false;
};

// The wheel forces at one instant inside a tick.
struct ForceSample {
  double at_s = 0.0;  // time since the start of the tick
  std::array<WheelOutput, kWheels> wheel{};
  std::array<double, kWheelsets> sum_y_N{};
};

struct TickOutput {
  // Force samples per tick, evenly spaced, the last at the tick's end. EN 14363 evaluates its
  // sliding means at least every 0.5 m of travel, and above 360 km/h one 5 ms tick covers more:
  // with two samples (half-way and at the end: after n/2 and n of the tick's n RK4 sub-steps)
  // they are V x 2.5 ms apart, 0.45 m at the model's 650 km/h envelope.
  static constexpr int kSamplesPerTick = 2;

  std::array<WheelOutput, kWheels> wheel{};
  // Net lateral force of the rails on each wheelset, positive to the left (= Y_R - Y_L):
  // the axle's track-shift force Sigma-Y.
  std::array<double, kWheelsets> sum_y_N{};
  double dq_max = 0.0;         // largest Y/Q over wheels that are not lifted
  int dq_max_wheel = -1;       // its wheel index, -1 if every wheel lifted
  double unloading_max = 0.0;  // largest unloading over all wheels
  int unloading_max_wheel = -1;
  // The flanging wheel: of the wheels not lifted, the one with the steepest contact, and that
  // contact angle, live (Nadal's limit follows from it: nadal.hpp in the monitor core). -1 and 0
  // if every wheel is lifted.
  int flanging_wheel = -1;
  double flanging_contact_angle_rad = 0.0;
  StatusFlags status = kStatusOk;
  // The samples of this tick in time order; sample.back() is the tick's end (`wheel`, `sum_y_N`).
  std::array<ForceSample, kSamplesPerTick> sample{};
};

}  // namespace derail::model
