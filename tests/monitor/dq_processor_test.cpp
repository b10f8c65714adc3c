// Y/Q processing: the 2 m sliding mean by distance and the minimum duration.
#include "derail/monitor/dq_processor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace derail::monitor;

namespace {

constexpr double kDt = 0.005;
constexpr int kSpikeWheel = 3;

double step_m(double kmh) { return kmh / 3.6 * kDt; }

DqProcessor::WheelValues all(double v) {
  DqProcessor::WheelValues a{};
  a.fill(v);
  return a;
}

const DqProcessor::WheelFlags kNoLift{};

// Heap, as the monitor holds it (its history is about 10 kB).
std::unique_ptr<DqProcessor> make(DqProcessing mode) {
  DqProcessorConfig c;
  c.mode = mode;
  return std::make_unique<DqProcessor>(c);
}

void run(DqProcessor& p, double value, double kmh, int ticks) {
  for (int k = 0; k < ticks; ++k) p.update(all(value), kNoLift, step_m(kmh), kDt);
}

}  // namespace

class MeanAtSpeed : public ::testing::TestWithParam<double> {};

TEST_P(MeanAtSpeed, OneTickSpikeIsDilutedByDistancePerTickOver2m) {
  const double kmh = GetParam();
  const double d = step_m(kmh);
  const double h = 1.0;
  auto p = make(DqProcessing::sliding_mean_by_distance);
  run(*p, 0.0, kmh, 2000);
  auto spike = all(0.0);
  spike[kSpikeWheel] = h;
  p->update(spike, kNoLift, d, kDt);
  EXPECT_NEAR(p->processed()[kSpikeWheel], h * d / 2.0, 1e-12);
  EXPECT_EQ(p->processed()[0], 0.0);
  int wheel = -2;
  EXPECT_NEAR(p->max_processed(&wheel), h * d / 2.0, 1e-12);
  EXPECT_EQ(wheel, kSpikeWheel);

  // It stays in the window while less than 2 m has been travelled since, never growing, and has
  // gone once 2 m has.
  const int ticks_to_leave = static_cast<int>(std::ceil(2.0 / d - 1e-9));
  double largest = 0.0;
  for (int k = 1; k < ticks_to_leave; ++k) {
    p->update(all(0.0), kNoLift, d, kDt);
    largest = std::max(largest, p->processed()[kSpikeWheel]);
    EXPECT_GT(p->processed()[kSpikeWheel], 0.0) << "tick " << k;
  }
  EXPECT_LE(largest, h * d / 2.0 + 1e-12);
  p->update(all(0.0), kNoLift, d, kDt);
  EXPECT_EQ(p->processed()[kSpikeWheel], 0.0);
  EXPECT_NEAR(p->window_covered(), 2.0, 1e-9);
}

TEST_P(MeanAtSpeed, SustainedValuePassesUnchanged) {
  const double kmh = GetParam();
  auto p = make(DqProcessing::sliding_mean_by_distance);
  for (int k = 0; k < 1000; ++k) {
    run(*p, 0.7, kmh, 1);
    for (double v : p->processed()) ASSERT_NEAR(v, 0.7, 1e-12) << "tick " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Speeds, MeanAtSpeed, ::testing::Values(50.0, 150.0, 350.0));

TEST(DqMean, WeighsEachSampleByItsDistance) {
  auto p = make(DqProcessing::sliding_mean_by_distance);
  p->update(all(0.2), kNoLift, 0.3, kDt);
  p->update(all(0.8), kNoLift, 0.1, kDt);
  // Both fully inside 2 m: (0.2 * 0.3 + 0.8 * 0.1) / 0.4.
  EXPECT_NEAR(p->processed()[0], 0.35, 1e-12);
  EXPECT_NEAR(p->window_covered(), 0.4, 1e-12);
  // After a 1.9 m tick the window holds 0.1 m of the 0.8 sample and none of the 0.2 one.
  p->update(all(0.0), kNoLift, 1.9, kDt);
  EXPECT_NEAR(p->processed()[0], 0.8 * 0.1 / 2.0, 1e-12);
  // A tick longer than the window is the window on its own.
  p->update(all(0.4), kNoLift, 5.0, kDt);
  EXPECT_NEAR(p->processed()[0], 0.4, 1e-12);
}

TEST(DqMean, RunningBackwardsFillsTheWindowToo) {
  auto p = make(DqProcessing::sliding_mean_by_distance);
  p->update(all(0.2), kNoLift, -1.0, kDt);
  p->update(all(0.6), kNoLift, -1.0, kDt);
  EXPECT_NEAR(p->processed()[0], 0.4, 1e-12);
}

TEST(DqMean, AtVeryLowSpeedTheWindowStaysCoveredAndASpikeCountsByItsDistance) {
  const double kmh = 0.5;  // 0.694 mm per update: 2880 updates in 2 m, held in 128 entries
  const double d = step_m(kmh);
  auto p = make(DqProcessing::sliding_mean_by_distance);
  run(*p, 0.0, kmh, 5000);
  EXPECT_NEAR(p->window_covered(), 2.0, 1e-9);
  auto spike = all(0.0);
  spike[kSpikeWheel] = 1.0;
  p->update(spike, kNoLift, d, kDt);
  // Merged into an entry of zeros, the spike still weighs its own distance in the 2 m mean.
  EXPECT_NEAR(p->processed()[kSpikeWheel], d / 2.0, 1e-15);
  run(*p, 0.0, kmh, static_cast<int>(1.9 / d));
  EXPECT_GT(p->processed()[kSpikeWheel], 0.0);
  // Gone once 2 m and the entry that held it (at most 2 m / 120 and an update) have passed.
  run(*p, 0.0, kmh, static_cast<int>((0.1 + 2.0 / 120.0 + d) / d) + 1);
  EXPECT_EQ(p->processed()[kSpikeWheel], 0.0);
}

// Below 24 km/h the entries merge updates: against the exact mean of every update over the last
// 2 m (computed here from the whole history), the binned mean differs only by the oldest entry
// being weighted as a whole, at most max|Y/Q| x (2 m / 120) / 2 m.
TEST(DqMean, BinnedMeanAtLowSpeedWithin1PercentOfTheExactMean) {
  for (const double kmh : {3.0, 10.0, 20.0}) {
    const double d = step_m(kmh);
    auto p = make(DqProcessing::sliding_mean_by_distance);
    std::vector<double> history;
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double x = 0.5 + 0.4 * std::sin(k * d / 0.37);  // Y/Q varying over 2.3 m of travel
      p->update(all(x), kNoLift, d, kDt);
      history.push_back(x);
      if (static_cast<double>(history.size()) * d < 2.0) continue;
      double sum = 0.0, remaining = 2.0;
      for (auto it = history.rbegin(); it != history.rend() && remaining > 1e-12; ++it) {
        const double w = std::min(d, remaining);
        sum += w * *it;
        remaining -= w;
      }
      worst = std::max(worst, std::fabs(p->processed()[0] - sum / 2.0));
    }
    EXPECT_LT(worst, 0.9 / 120.0) << kmh << " km/h";
    EXPECT_GT(worst, 0.0) << kmh << " km/h: the bins should show at this speed";
  }
}

// From 24 km/h (16.7 mm an update) every update is an entry of its own: the exact mean.
TEST(DqMean, AtOrAbove24KmhEveryUpdateIsItsOwnEntry) {
  const double kmh = 24.1;
  const double d = step_m(kmh);
  auto p = make(DqProcessing::sliding_mean_by_distance);
  std::vector<double> history;
  for (int k = 0; k < 2000; ++k) {
    const double x = 0.5 + 0.4 * std::sin(k * 0.37);
    p->update(all(x), kNoLift, d, kDt);
    history.push_back(x);
  }
  double sum = 0.0, remaining = 2.0;
  for (auto it = history.rbegin(); it != history.rend() && remaining > 1e-9; ++it) {
    const double w = std::min(d, remaining);
    sum += w * *it;
    remaining -= w;
  }
  EXPECT_NEAR(p->processed()[0], sum / 2.0, 1e-12);
}

TEST(DqMean, AtStandstillTheLastValueHolds) {
  auto p = make(DqProcessing::sliding_mean_by_distance);
  run(*p, 0.5, 100.0, 200);
  for (int k = 0; k < 5000; ++k) p->update(all(0.9), kNoLift, 0.0, kDt);
  EXPECT_NEAR(p->processed()[0], 0.5, 1e-12);
  // A lift at standstill still shows while it lasts.
  DqProcessor::WheelFlags lift{};
  lift[5] = true;
  p->update(all(0.9), lift, 0.0, kDt);
  EXPECT_TRUE(p->lifted_in_window()[5]);
  p->update(all(0.9), kNoLift, 0.0, kDt);
  EXPECT_FALSE(p->lifted_in_window()[5]);
  // Moving again, the new values come in by distance.
  p->update(all(0.9), kNoLift, 1.0, kDt);
  EXPECT_NEAR(p->processed()[0], 0.7, 1e-12);
  // Non-finite distance counts as standstill.
  p->update(all(0.1), kNoLift, NAN, kDt);
  EXPECT_NEAR(p->processed()[0], 0.7, 1e-12);
}

TEST(DqMean, LiftedWheelIsNotAveragedButFlaggedForTheWindow) {
  const double kmh = 150.0;
  const double d = step_m(kmh);
  auto p = make(DqProcessing::sliding_mean_by_distance);
  run(*p, 0.5, kmh, 100);
  DqProcessor::WheelFlags lift{};
  lift[2] = true;
  auto dq = all(0.5);
  dq[2] = 0.0;  // the model's placeholder for a lifted wheel: must not pull the mean down
  p->update(dq, lift, d, kDt);
  EXPECT_NEAR(p->processed()[2], 0.5, 1e-12);
  EXPECT_TRUE(p->lifted_in_window()[2]);
  EXPECT_FALSE(p->lifted_in_window()[1]);
  int wheel = -2;
  EXPECT_TRUE(p->any_lifted(&wheel));
  EXPECT_EQ(wheel, 2);
  // The flag lasts as long as the lifted tick is inside the 2 m window.
  const int ticks_to_leave = static_cast<int>(std::ceil(2.0 / d - 1e-9));
  for (int k = 1; k < ticks_to_leave; ++k) {
    run(*p, 0.5, kmh, 1);
    ASSERT_TRUE(p->lifted_in_window()[2]) << "tick " << k;
  }
  run(*p, 0.5, kmh, 1);
  EXPECT_FALSE(p->lifted_in_window()[2]);
  EXPECT_FALSE(p->any_lifted(&wheel));
  EXPECT_EQ(wheel, -1);
}

TEST(DqMean, WheelLiftedForTheWholeWindowHasNoValue) {
  auto p = make(DqProcessing::sliding_mean_by_distance);
  auto dq = all(0.3);
  dq[7] = 0.0;
  dq[4] = 0.6;
  DqProcessor::WheelFlags lift{};
  lift[7] = true;
  for (int k = 0; k < 50; ++k) p->update(dq, lift, 0.2, kDt);
  EXPECT_FALSE(p->has_value()[7]);
  EXPECT_EQ(p->processed()[7], 0.0);
  EXPECT_TRUE(p->has_value()[4]);
  int wheel = -2;
  EXPECT_NEAR(p->max_processed(&wheel), 0.6, 1e-12);
  EXPECT_EQ(wheel, 4);
  // Every wheel lifted: no value anywhere.
  DqProcessor::WheelFlags every{};
  every.fill(true);
  for (int k = 0; k < 50; ++k) p->update(all(0.0), every, 0.2, kDt);
  EXPECT_EQ(p->max_processed(&wheel), 0.0);
  EXPECT_EQ(wheel, -1);
}

TEST(DqMean, NonFiniteRawValueIsLeftOut) {
  auto p = make(DqProcessing::sliding_mean_by_distance);
  run(*p, 0.4, 100.0, 100);
  auto dq = all(0.4);
  dq[1] = NAN;
  p->update(dq, kNoLift, step_m(100.0), kDt);
  EXPECT_NEAR(p->processed()[1], 0.4, 1e-12);
  EXPECT_FALSE(p->lifted_in_window()[1]);
}

TEST(DqDuration, NineTickSpikeNeverPassesTenTicksDoes) {
  for (int length : {1, 5, 9}) {
    auto p = make(DqProcessing::min_duration);
    run(*p, 0.2, 200.0, 100);
    auto spike = all(0.2);
    spike[kSpikeWheel] = 1.0;
    double largest = 0.0;
    for (int k = 0; k < length; ++k) {
      p->update(spike, kNoLift, step_m(200.0), kDt);
      largest = std::max(largest, p->processed()[kSpikeWheel]);
    }
    for (int k = 0; k < 50; ++k) {
      run(*p, 0.2, 200.0, 1);
      largest = std::max(largest, p->processed()[kSpikeWheel]);
    }
    EXPECT_NEAR(largest, 0.2, 1e-15) << length << " ticks";
  }
  auto p = make(DqProcessing::min_duration);
  run(*p, 0.2, 200.0, 100);
  auto spike = all(0.2);
  spike[kSpikeWheel] = 1.0;
  for (int k = 1; k <= 9; ++k) {
    p->update(spike, kNoLift, step_m(200.0), kDt);
    ASSERT_EQ(p->processed()[kSpikeWheel], 0.2) << "tick " << k;
  }
  p->update(spike, kNoLift, step_m(200.0), kDt);
  EXPECT_EQ(p->processed()[kSpikeWheel], 1.0);
  EXPECT_EQ(p->processed()[0], 0.2);
  // Back down at once: the minimum takes the first low sample.
  run(*p, 0.2, 200.0, 1);
  EXPECT_EQ(p->processed()[kSpikeWheel], 0.2);
}

TEST(DqDuration, DoesNotDependOnSpeedAndRunsAtStandstill) {
  auto p = make(DqProcessing::min_duration);
  for (int k = 0; k < 9; ++k) p->update(all(0.9), kNoLift, 0.0, kDt);
  // After reset the value has not been sustained yet: it counts as 0.
  EXPECT_EQ(p->processed()[0], 0.0);
  p->update(all(0.9), kNoLift, 0.0, kDt);
  EXPECT_EQ(p->processed()[0], 0.9);
  EXPECT_NEAR(p->window_covered(), 0.05, 1e-9);
  // No time: hold.
  p->update(all(0.1), kNoLift, 0.0, 0.0);
  EXPECT_EQ(p->processed()[0], 0.9);
}

TEST(DqDuration, LiftBreaksTheDurationAndIsFlagged) {
  auto p = make(DqProcessing::min_duration);
  run(*p, 1.0, 200.0, 20);
  DqProcessor::WheelFlags lift{};
  lift[0] = true;
  auto dq = all(1.0);
  dq[0] = 0.0;
  p->update(dq, lift, step_m(200.0), kDt);
  EXPECT_TRUE(p->lifted_in_window()[0]);
  EXPECT_EQ(p->processed()[0], 0.0);  // nine valid ticks in the window: not sustained
  EXPECT_EQ(p->processed()[1], 1.0);
  for (int k = 1; k < 10; ++k) {
    run(*p, 1.0, 200.0, 1);
    ASSERT_TRUE(p->lifted_in_window()[0]) << k;
    ASSERT_EQ(p->processed()[0], 0.0) << k;
  }
  run(*p, 1.0, 200.0, 1);
  EXPECT_FALSE(p->lifted_in_window()[0]);
  EXPECT_EQ(p->processed()[0], 1.0);
}

TEST(DqDuration, NegativeValuesAreSustainedMinimumsToo) {
  auto p = make(DqProcessing::min_duration);
  run(*p, -0.3, 100.0, 3);
  EXPECT_EQ(p->processed()[0], -0.3);
}

TEST(DqProcessor, ResetForgetsEverything) {
  auto p = make(DqProcessing::sliding_mean_by_distance);
  DqProcessor::WheelFlags lift{};
  lift[6] = true;
  p->update(all(0.8), lift, 0.5, kDt);
  p->reset();
  EXPECT_EQ(p->max_processed(nullptr), 0.0);
  EXPECT_FALSE(p->any_lifted(nullptr));
  EXPECT_EQ(p->window_covered(), 0.0);
  p->update(all(0.3), kNoLift, 0.5, kDt);
  EXPECT_NEAR(p->processed()[6], 0.3, 1e-12);
}

TEST(DqProcessor, ParseValidateAndDefaults) {
  EXPECT_EQ(DqProcessor::parse("mean-2m"), DqProcessing::sliding_mean_by_distance);
  EXPECT_EQ(DqProcessor::parse("sliding-mean"), DqProcessing::sliding_mean_by_distance);
  EXPECT_EQ(DqProcessor::parse("duration"), DqProcessing::min_duration);
  EXPECT_EQ(DqProcessor::parse("min_duration"), DqProcessing::min_duration);
  EXPECT_FALSE(DqProcessor::parse("mean").has_value());
  EXPECT_FALSE(DqProcessor::parse("").has_value());
  EXPECT_TRUE(DqProcessor::validate({}).empty());
  DqProcessorConfig bad;
  bad.window_m = 0.0;
  EXPECT_EQ(DqProcessor::validate(bad).substr(0, 8), "window_m");
  bad = {};
  bad.min_duration_s = NAN;
  EXPECT_EQ(DqProcessor::validate(bad).substr(0, 14), "min_duration_s");
  // The constructor falls back to the defaults instead of throwing.
  bad.window_m = -1.0;
  auto p = std::make_unique<DqProcessor>(bad);
  EXPECT_EQ(p->config().window_m, 2.0);
  EXPECT_EQ(p->config().min_duration_s, 0.05);
  EXPECT_STREQ(to_string(DqProcessing::min_duration), "minimum duration");
}

// Both modes named; a mode outside the enumeration (a damaged code) named "?" and replaced by the
// default in the constructor, as the other invalid values are.
TEST(DqProcessor, ModeNamesAndAnUnknownModeFallsBackToTheDefault) {
  EXPECT_STREQ(to_string(DqProcessing::sliding_mean_by_distance), "sliding mean by distance");
  EXPECT_STREQ(to_string(static_cast<DqProcessing>(7)), "?");
  DqProcessorConfig bad;
  bad.mode = static_cast<DqProcessing>(7);
  auto p = std::make_unique<DqProcessor>(bad);
  EXPECT_EQ(p->config().mode, DqProcessorConfig{}.mode);
}
