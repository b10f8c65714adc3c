// A right-hand curve is the mirror image of the same left-hand curve: left and right wheels swap,
// y, roll and yaw change sign, z and pitch stay; with either contact model. Checked on a transient run (from a lateral
// offset) so every term of the model takes part.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle.hpp"

using namespace derail::model;

namespace {
double mirror_sign(int body, int dof) {
  (void)body;
  return (dof == static_cast<int>(Dof::z) || dof == static_cast<int>(Dof::pitch)) ? 1.0 : -1.0;
}
}  // namespace

class MirrorSymmetry : public ::testing::TestWithParam<std::tuple<CreepLaw, ContactModel>> {};

TEST_P(MirrorSymmetry, RightCurveMirrorsLeftCurveWithin1e9Relative) {
  VehicleParams p = default_high_speed_vehicle();
  p.creep_law = std::get<0>(GetParam());
  p.contact_model = std::get<1>(GetParam());
  Vehicle left(p), right(p);
  const double kappa = 1.0 / 1500.0;
  // Far enough out for a flange contact: the profile's flange (45 degrees) from 6.3 mm, the cone's
  // flange spring from its 9.1 mm clearance (reached from 2 mm by the transient).
  const double y0 = p.contact_model == ContactModel::profile ? 7e-3 : 2e-3;
  VehicleState s0;
  for (int i = 0; i < kWheelsets; ++i) s0.pos(VehicleState::wheelset(i), Dof::y) = y0;
  VehicleState s0m;
  for (int i = 0; i < kWheelsets; ++i) s0m.pos(VehicleState::wheelset(i), Dof::y) = -y0;
  left.set_state(s0);
  right.set_state(s0m);
  const TrackInput in_l = TrackInput::uniform(60.0, kappa, cant_angle_rad(0.1, kappa));
  const TrackInput in_r = TrackInput::uniform(60.0, -kappa, cant_angle_rad(0.1, -kappa));
  bool saw_flange = false;
  for (int k = 0; k < 1000; ++k) {
    const TickOutput& a = left.step(in_l);
    const TickOutput& b = right.step(in_r);
    for (int ws = 0; ws < kWheelsets; ++ws) {
      for (int s = 0; s < 2; ++s) {
        const auto& wa = a.wheel[static_cast<unsigned>(wheel_index(ws, s))];
        const auto& wb = b.wheel[static_cast<unsigned>(wheel_index(ws, 1 - s))];
        ASSERT_NEAR(wa.Y_N, wb.Y_N, 1e-9 * (1.0 + std::abs(wa.Y_N)))
            << "tick " << k << " wheel " << wheel_name(wheel_index(ws, s));
        ASSERT_NEAR(wa.Q_N, wb.Q_N, 1e-9 * wa.Q_N) << "tick " << k;
        ASSERT_EQ(wa.flange_contact, wb.flange_contact);
        saw_flange = saw_flange || wa.flange_contact;
      }
    }
    for (int body = 0; body < kBodies; ++body) {
      for (int dof = 0; dof < 5; ++dof) {
        const int i = dof_index(body, dof);
        if (i < 0) continue;
        const double qa = left.state().q[i], qb = right.state().q[i];
        ASSERT_NEAR(qa, mirror_sign(body, dof) * qb, 1e-9 * (1e-6 + std::abs(qa)))
            << body_name(body) << "." << dof_name(dof);
      }
    }
  }
  EXPECT_TRUE(saw_flange) << "the case should exercise flange contact";
}

INSTANTIATE_TEST_SUITE_P(CreepLawsAndContacts, MirrorSymmetry,
                         ::testing::Combine(::testing::Values(CreepLaw::linear, CreepLaw::heuristic),
                                            ::testing::Values(ContactModel::profile, ContactModel::conical)));
