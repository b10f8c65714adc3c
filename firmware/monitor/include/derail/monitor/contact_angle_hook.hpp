#pragma once
// The wheel-rail contact's live contact angle of a flanging wheel, from which its Nadal limit
// follows. The model's profile contact reports every wheel's contact angle (model::WheelOutput::
// contact_angle_rad: its steepest loaded patch, docs/physics.md 5A) and whether that patch is on the
// flange (flange_contact: 45 degrees or more). model_contact_angle() gives the angle of a wheel on
// its flange, and the FRA single-wheel limit and Weinstock's limit follow it per wheel and per force
// sample (CriteriaEvaluator). A wheel on its tread or flange root (below 45 degrees: the steeper
// flank still lies ahead, and Nadal of the present angle is not the angle it would climb at), a
// lifted wheel and the conical contact (a cone's angle with a flange spring that has none) give "no
// angle": the configured flange angle applies (criteria.flange_angle_deg). Tests inject their own
// source to show that the limits follow it.
#include "derail/model/tick_output.hpp"

namespace derail::monitor {

// True and the contact angle (rad, 0 < angle < pi/2) of this wheel's flange contact, or false
// when the model provides none (the configured flange angle applies).
using ContactAngleSource = bool (*)(const model::WheelOutput& wheel, double& contact_angle_rad);

// A flange contact's angle is at least this (the model's flange_contact threshold, sin 45 deg).
inline constexpr double kFlangeContactMinAngleRad = 0.78539816339744831;  // pi/4

inline bool model_contact_angle(const model::WheelOutput& wheel, double& contact_angle_rad) {
  const double a = wheel.contact_angle_rad;
  if (wheel.lifted || !wheel.flange_contact || !(a >= kFlangeContactMinAngleRad) || !(a < 1.5707963267948966)) {
    return false;
  }
  contact_angle_rad = a;
  return true;
}

}  // namespace derail::monitor
