// Everything that can go wrong at run time gives a status, never a NaN on an output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "support/model_runs.hpp"

using namespace derail::model;

namespace {
void expect_outputs_finite(const TickOutput& out) {
  for (const WheelOutput& w : out.wheel) {
    EXPECT_TRUE(std::isfinite(w.Y_N) && std::isfinite(w.Q_N) && std::isfinite(w.dq) && std::isfinite(w.unloading));
  }
  for (double f : out.sum_y_N) EXPECT_TRUE(std::isfinite(f));
  EXPECT_TRUE(std::isfinite(out.dq_max));
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST(ModelRobustness, NonFiniteOrNegativeInputIsFlaggedAndNotStepped) {
  Vehicle v(default_high_speed_vehicle());
  derail::test::run_for(v, TrackInput::uniform(80.0, 1.0 / 3000.0, 0.05), 1.0);
  const VehicleState before = v.state();
  for (TrackInput bad :
       {TrackInput::uniform(kNaN, 0.0, 0.0), TrackInput::uniform(-1.0, 0.0, 0.0), TrackInput::uniform(80.0, kNaN, 0.0),
        TrackInput::uniform(80.0, 0.0, 1.0), TrackInput::uniform(80.0, 0.0, 0.0, kNaN, 0.0),
        TrackInput::uniform(80.0, 0.0, 0.0, 0.0, kNaN)}) {
    const TickOutput& out = v.step(bad);
    EXPECT_NE(out.status & kStatusInvalidInput, 0);
    EXPECT_EQ(v.state().q, before.q);
    expect_outputs_finite(out);
  }
  TrackInput irr = TrackInput::uniform(80.0, 0.0, 0.0);
  irr.at[2].rail_vertical_m[1] = std::numeric_limits<double>::infinity();
  EXPECT_NE(v.step(irr).status & kStatusInvalidInput, 0);
  // A good input afterwards steps again and clears the flag.
  EXPECT_EQ(v.step(TrackInput::uniform(80.0, 1.0 / 3000.0, 0.05)).status & kStatusInvalidInput, 0);
}

TEST(ModelRobustness, NonFiniteStateIsDetectedAndReset) {
  Vehicle v(default_high_speed_vehicle());
  VehicleState s;
  s.pos(Body::bogie2, Dof::roll) = kNaN;
  v.set_state(s);
  const TickOutput& out = v.step(TrackInput::uniform(50.0, 0.0, 0.0));
  EXPECT_NE(out.status & kStatusModelReset, 0);
  EXPECT_EQ(v.resets(), 1);
  EXPECT_EQ(v.state().q.cwiseAbs().maxCoeff(), 0.0);
  expect_outputs_finite(out);
}

TEST(ModelRobustness, OverturningIsDetectedResetAndReported) {
  // 650 km/h on R = 2000 m without cant: 1.66 g unbalanced; the vehicle overturns within ticks.
  Vehicle v(default_high_speed_vehicle());
  bool lifted = false, reset = false;
  for (int k = 0; k < 400; ++k) {
    const TickOutput& out = v.step(TrackInput::uniform(kmh_to_mps(650.0), 1.0 / 2000.0, 0.0));
    expect_outputs_finite(out);
    lifted = lifted || (out.status & kStatusWheelLift);
    reset = reset || (out.status & kStatusModelReset);
    for (const WheelOutput& w : out.wheel) {
      if (w.lifted) {
        EXPECT_EQ(w.Q_N, 0.0);
      }
    }
  }
  EXPECT_TRUE(lifted);
  EXPECT_TRUE(reset);
}

TEST(ModelRobustness, StandstillAndCreepSpeedStayFiniteWithoutReset) {
  for (double speed : {0.0, 0.5, 2.0, 5.0}) {
    Vehicle v(default_high_speed_vehicle());
    VehicleState s;
    for (int i = 0; i < kWheelsets; ++i) s.pos(VehicleState::wheelset(i), Dof::y) = 3e-3;
    v.set_state(s);
    for (int k = 0; k < 2000; ++k) {
      const TickOutput& out = v.step(TrackInput::uniform(speed, 1.0 / 300.0, cant_angle_rad(0.1, 1.0 / 300.0)));
      ASSERT_EQ(out.status & kStatusModelReset, 0) << "speed " << speed << " tick " << k;
      expect_outputs_finite(out);
    }
  }
}

TEST(ModelRobustness, SpeedAboveEnvelopeIsFlagged) {
  Vehicle v(default_high_speed_vehicle());
  EXPECT_NE(v.step(TrackInput::uniform(kmh_to_mps(700.0), 0.0, 0.0)).status & kStatusOutsideEnvelope, 0);
  EXPECT_EQ(v.step(TrackInput::uniform(kmh_to_mps(600.0), 0.0, 0.0)).status & kStatusOutsideEnvelope, 0);
}

TEST(ModelRobustness, StatusNames) {
  char name[96];
  status_to_chars(kStatusOk, name, static_cast<int>(sizeof name));
  EXPECT_STREQ(name, "ok");
  status_to_chars(kStatusFlangeContact | kStatusWheelLift, name, static_cast<int>(sizeof name));
  EXPECT_STREQ(name, "flange+lift");
  char small[4];
  status_to_chars(kStatusModelReset, small, 4);
  EXPECT_STREQ(small, "res");
}

// A profile-contact vehicle whose table is neither given nor built in (hash 0: no table) says so
// from the start and is never stepped: its state stays at equilibrium, its ticks still count.
TEST(ModelRobustness, ProfileContactWithoutItsTableIsFlaggedAndNotStepped) {
  VehicleParams p = default_high_speed_vehicle();
  p.contact_model = ContactModel::profile;
  p.contact_table_hash = 0;
  Vehicle v(p);
  EXPECT_NE(v.output().status & kStatusNoContactTable, 0);
  const VehicleState before = v.state();
  for (int i = 0; i < 3; ++i) {
    const TickOutput& out = v.step(TrackInput::uniform(80.0, 1.0 / 3000.0, 0.05));
    EXPECT_NE(out.status & kStatusNoContactTable, 0);
  }
  EXPECT_EQ(v.ticks(), 3);
  EXPECT_EQ(v.state().q, before.q);
}
