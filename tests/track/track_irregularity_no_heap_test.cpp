// Sampling a TrackIrregularity allocates nothing (construction may): apply() and sample() over a
// generated (periodic, uniform) and a measured (non-uniform) profile, and a vehicle run fed by them.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/track/track_irregularity.hpp"
#include "support/alloc_guard.hpp"

using namespace derail::model;
using namespace derail::track;

TEST(TrackIrregularityNoHeap, GuardCatchesAnAllocation) {
  derail::test::AllocGuard guard;
  auto v = std::make_unique<std::vector<int>>(100);
  EXPECT_GE(guard.allocations(), 2u);
}

TEST(TrackIrregularityNoHeap, SamplingAndTicksAllocateNothing) {
  SpectrumOptions o;
  o.length_m = 600.0;
  const auto gen = TrackIrregularity::from_spectrum(Spectrum::german_high, 5, o);
  ASSERT_TRUE(gen.ok());
  const std::vector<double> d{0.0, 0.3, 1.0, 2.5, 4.0};
  const std::vector<double> z{0.0, 1e-3, -1e-3, 2e-3, 0.0};
  const auto meas = TrackIrregularity::from_samples(d, z, z, z, z);
  ASSERT_TRUE(meas.ok());
  auto v = std::make_unique<Vehicle>(default_high_speed_vehicle());
  const auto& x = v->dynamics().topology().body_x_m;
  const double speed = kmh_to_mps(300.0);

  derail::test::AllocGuard guard;
  double checksum = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double s = -50.0 + 0.417 * k;  // crosses the period and the measured profile's ends
    TrackPoint p;
    meas.track.apply(s * 0.01, speed, p);
    checksum += p.rail_vertical_m[0];
    checksum += gen.track.sample(s).value_m[1];
  }
  double s = 0.0;
  for (int k = 0; k < 400; ++k) {
    TrackInput in = TrackInput::uniform(speed, 0.0, 0.0);
    for (int i = 0; i < kWheelsets; ++i) gen.track.apply(s + x[3 + i], speed, in.at[i]);
    v->step(in);
    s += speed * Vehicle::kTick_s;
  }
  EXPECT_EQ(guard.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(checksum));
}
