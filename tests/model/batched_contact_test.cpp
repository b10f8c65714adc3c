// The derivative computes the four wheelsets' contacts at once, phase by phase
// (profile_wheelset_contacts, wheelset_contacts), so that their chains of divisions, roots and
// square roots overlap. Each wheelset must get the bits it gets alone, for both contacts and both
// creep laws, from four different motions: on the tread, at the flange root, on the flange, and
// lifted by a raised axle, with curvature, rail irregularities and their rates.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/profile_contact.hpp"
#include "derail/model/vehicle_dynamics.hpp"
#include "derail/model/wheel_rail_contact.hpp"

using namespace derail::model;

namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expect_same_bits(const WheelsetContact& alone, const WheelsetContact& together, unsigned wheelset) {
  EXPECT_EQ(bits(alone.force_y_N), bits(together.force_y_N)) << wheelset;
  EXPECT_EQ(bits(alone.force_z_N), bits(together.force_z_N)) << wheelset;
  EXPECT_EQ(bits(alone.moment_x_Nm), bits(together.moment_x_Nm)) << wheelset;
  EXPECT_EQ(bits(alone.moment_z_Nm), bits(together.moment_z_Nm)) << wheelset;
  EXPECT_EQ(alone.beyond_table, together.beyond_table) << wheelset;
  for (unsigned s = 0; s < 2; ++s) {
    const WheelRailForces &a = alone.wheel[s], &b = together.wheel[s];
    EXPECT_EQ(bits(a.Y_N), bits(b.Y_N)) << wheelset << s;
    EXPECT_EQ(bits(a.Q_N), bits(b.Q_N)) << wheelset << s;
    EXPECT_EQ(bits(a.creep_x_N), bits(b.creep_x_N)) << wheelset << s;
    EXPECT_EQ(bits(a.contact_sin), bits(b.contact_sin)) << wheelset << s;
    EXPECT_EQ(a.lifted, b.lifted) << wheelset << s;
    EXPECT_EQ(a.flange_contact, b.flange_contact) << wheelset << s;
  }
}

// The flange: at 8.5 mm the profile's (the S1002 flank), at 9.5 mm past the conical contact's 9.1
// mm dead band.
struct Inputs {
  explicit Inputs(double flange_shift_m)
      : motion{{{0.001, -1e-5, 2e-4, 1e-3, 0.01, 0.002, 0.01, -0.02},
                {0.0058, 0.0, -1e-4, -2e-3, -0.03, 0.0, 0.02, 0.01},
                {flange_shift_m, -2e-4, 3e-4, 4e-3, 0.05, -0.01, -0.03, 0.04},
                {-0.002, 0.004, 0.0, 0.0, 0.0, 0.1, 0.0, 0.0}}} {
    for (unsigned i = 0; i < static_cast<unsigned>(kWheelsets); ++i) {
      rail[i].rail_lateral_m = {1e-4 * i, -2e-4};
      rail[i].rail_vertical_m = {-3e-4, 1e-4 * i};
      rail[i].rail_lateral_rate_mps = {0.002, -0.001 * i};
      rail[i].rail_vertical_rate_mps = {0.001 * i, 0.003};
      kappa[i] = 1.0 / (1000.0 + 500.0 * i);
    }
  }
  std::array<WheelsetMotion, kWheelsets> motion;
  std::array<TrackPoint, kWheelsets> rail{};
  std::array<double, kWheelsets> kappa{};
  double speed_mps = 70.0;
};

// The motions reach the states they are for: some wheel on its flange, some lifted, most loaded.
void expect_states_covered(const std::array<WheelsetContact, kWheelsets>& together) {
  bool flange = false, lifted = false;
  int loaded = 0;
  for (const WheelsetContact& t : together)
    for (const WheelRailForces& f : t.wheel) {
      flange = flange || f.flange_contact;
      lifted = lifted || f.lifted;
      loaded += f.lifted ? 0 : 1;
    }
  EXPECT_TRUE(flange);
  EXPECT_TRUE(lifted);
  EXPECT_GT(loaded, 4);
}

}  // namespace

TEST(BatchedContact, ProfileFourWheelsetsAtOnceGiveEachTheBitsItGetsAlone) {
  const Inputs in(0.0085);
  for (CreepLaw law : {CreepLaw::linear, CreepLaw::heuristic}) {
    VehicleParams p = default_high_speed_vehicle();
    p.creep_law = law;
    const VehicleDynamics d(p);
    const ProfileContactParams& c = d.profile_contact_params();
    std::array<WheelsetContact, kWheelsets> together;
    profile_wheelset_contacts(c, kWheelsets, in.motion.data(), in.rail.data(), in.speed_mps, in.kappa.data(),
                              together.data());
    for (unsigned i = 0; i < static_cast<unsigned>(kWheelsets); ++i)
      expect_same_bits(profile_wheelset_contact(c, in.motion[i], in.rail[i], in.speed_mps, in.kappa[i]), together[i],
                       i);
    expect_states_covered(together);
  }
}

TEST(BatchedContact, ConicalFourWheelsetsAtOnceGiveEachTheBitsItGetsAlone) {
  const Inputs in(0.0095);
  for (CreepLaw law : {CreepLaw::linear, CreepLaw::heuristic}) {
    VehicleParams p = default_high_speed_vehicle();
    p.creep_law = law;
    p.contact_model = ContactModel::conical;
    const VehicleDynamics d(p);
    const ContactParams& c = d.contact_params();
    std::array<WheelsetContact, kWheelsets> together;
    wheelset_contacts(c, kWheelsets, in.motion.data(), in.rail.data(), in.speed_mps, in.kappa.data(), together.data());
    for (unsigned i = 0; i < static_cast<unsigned>(kWheelsets); ++i)
      expect_same_bits(wheelset_contact(c, in.motion[i], in.rail[i], in.speed_mps, in.kappa[i]), together[i], i);
    expect_states_covered(together);
  }
}
