// The picture of a monitor run is drawn from the logs alone: the series decoded from synthetic
// input and output frames are the values encoded into them (to the signals' resolution), the
// distance is the integral of the logged speed, and the picture is written whole (PNG signature)
// or, for a name gnuplot cannot draw, not at all with the file named in the error.
#include "derail/tools/monitor_run_plot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"

using namespace derail;

namespace {

constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

candump::LoggedFrame logged(const can::EncodeResult& e, std::int64_t t_ns) {
  candump::InterfaceName iface;
  iface.assign("can0");
  return candump::from_can_frame(e.frame, t_ns, iface);
}

// 2 s at 72 km/h (20 m/s) on straight track, then R 1000 m / 100 mm; the monitor's answer every
// 5 ms: level caution from 1 s, Y/Q of wheel 2R = 0.1 t, Sum Y axle 1 = 10 t kN, an alert at 10 Hz.
struct Logs {
  std::vector<candump::LoggedFrame> in, out;
  Logs() {
    can::E2eCounter vm, tg;
    for (int k = 0; k <= 400; ++k) {
      const std::int64_t t = kT0 + k * 10'000'000LL;
      in.push_back(logged(can::encode(can::VehicleMotion{72.0, 0.0, true, vm.next()}), t));
      if (k % 5 == 0) {
        const bool curve = k >= 200;
        in.push_back(logged(can::encode(can::TrackGeometry{curve ? 1e-3 : 0.0, curve ? 100.0 : 0.0, true, tg.next()}),
                            t + 1'000'000));
      }
    }
    for (int k = 0; k < 800; ++k) {
      const std::int64_t t = kT0 + 2'000'000 + k * 5'000'000LL;
      const double ts = static_cast<double>(t - kT0) * 1e-9;
      const auto level = ts >= 1.0 ? monitor::AlertLevel::caution : monitor::AlertLevel::normal;
      out.push_back(logged(can::encode(can::DerailmentStatus{level, 0.1 * ts, 3, 0, 0.65, 0}), t));
      out.push_back(logged(can::encode(can::DerailmentWheelsA{{0.0, 0.0, 0.0, 0.1 * ts}, 0}), t));
      out.push_back(logged(can::encode(can::DerailmentWheelsB{{0.0, 0.0, 0.0, 0.0}, 0}), t));
      out.push_back(logged(can::encode(can::AxleForces{{10.0 * ts, 0.0, 0.0, 0.0}, 0}), t));
      out.push_back(logged(can::encode(can::DerailmentCriteriaB{10.0 * ts, 0.0, 0.0, 0.0, 0.02 * ts, 0}), t));
      if (k % 20 == 0) {
        out.push_back(logged(can::encode(can::DerailmentAlert{level, 0.1 * ts, 3, monitor::AlertReason::dq_now,
                                                              std::nullopt, 150.0, monitor::SafeSpeedSource::ahead, 0}),
                             t));
      }
      if (k % 200 == 0)
        out.push_back(logged(can::encode(can::DerailmentLimits{0.65, 0.8, 1.2, 0.95, 1.45, 43.4, 0}), t));
    }
  }
};

}  // namespace

TEST(MonitorRunPlot, SeriesAreTheFramesValuesAgainstTheIntegratedDistanceWithinTheirResolution) {
  const Logs logs;
  const tools::MonitorRunSeries s = tools::monitor_run_series(logs.in, logs.out);
  ASSERT_EQ(s.rows.size(), 800u);
  for (std::size_t k = 0; k < s.rows.size(); k += 37) {
    const auto& r = s.rows[k];
    const double t = 0.002 + 0.005 * static_cast<double>(k);
    EXPECT_NEAR(r.time_s, t, 1e-9);
    EXPECT_NEAR(r.distance_m, 20.0 * t, 1e-6) << k;  // 72 km/h from the first frame on
    EXPECT_NEAR(r.dq[3], 0.1 * t, 0.0005 + 1e-9) << k;
    EXPECT_NEAR(r.sum_y_kN[0], 10.0 * t, 0.05 + 1e-9) << k;
    EXPECT_NEAR(r.track_shift_kN, 10.0 * t, 0.05 + 1e-9) << k;
    EXPECT_NEAR(r.unloading, 0.02 * t, 0.001 + 1e-9) << k;
    EXPECT_EQ(r.level, t >= 1.0 ? 1 : 0) << k;
    EXPECT_NEAR(r.speed_kmh, 72.0, 1e-9);
    EXPECT_NEAR(r.safe_speed_kmh, 150.0, 1e-9);
    EXPECT_NEAR(r.curvature_per_km, t >= 2.002 ? 1.0 : 0.0, 1e-6) << k;
    EXPECT_NEAR(r.cant_mm, t >= 2.002 ? 100.0 : 0.0, 1e-9) << k;
  }
  EXPECT_NEAR(s.track_shift_kN, 43.4, 1e-9);
  EXPECT_NEAR(s.wheel_nadal, 0.95, 1e-9);
  EXPECT_NEAR(s.caution_dq, 0.65, 1e-9);
}

TEST(MonitorRunPlot, WritesAWholePngOrNothingNamingTheFile) {
  const Logs logs;
  const std::string dir = ::testing::TempDir();
  const std::string bad = dir + "derail_plot_" + std::to_string(::getpid()) + ".pdf";
  const tools::PlotResult refused = tools::plot_monitor_run(bad, logs.in, logs.out, "test");
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find(bad), std::string::npos) << refused.message;
  EXPECT_FALSE(std::ifstream(bad).good());
  const tools::PlotResult empty = tools::plot_monitor_run(dir + "x.png", logs.in, {}, "test");
  EXPECT_FALSE(empty.ok);
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const std::string png = dir + "derail_plot_" + std::to_string(::getpid()) + ".png";
  const tools::PlotResult p = tools::plot_monitor_run(png, logs.in, logs.out, "a test run");
  ASSERT_TRUE(p.ok) << p.message;
  std::ifstream f(png, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::remove(png.c_str());
}

TEST(MonitorRunPlot, LongRunIsDecimatedToMaxRowsKeepingEveryColumnsExtremesAndLevels) {
  // The same 800 ticks with a one-tick spike of Y/Q 1.5 and a one-tick critical level in the
  // middle, built as the run goes into at most 100 rows: the spike and the level survive.
  const Logs logs;
  tools::MonitorRunSeriesBuilder whole(logs.in.front().time_ns, logs.in.back().time_ns);
  tools::MonitorRunSeriesBuilder decimated(logs.in.front().time_ns, logs.in.back().time_ns, 100);
  std::size_t next_input = 0;
  for (candump::LoggedFrame f : logs.out) {
    for (; next_input < logs.in.size() && logs.in[next_input].time_ns <= f.time_ns; ++next_input) {
      const can::CanFrame in = candump::to_can_frame(logs.in[next_input]).frame;
      whole.input(in, logs.in[next_input].time_ns);
      decimated.input(in, logs.in[next_input].time_ns);
    }
    const bool spike = f.time_ns == kT0 + 2'000'000 + 401 * 5'000'000LL;
    if (spike && f.id == static_cast<std::uint32_t>(can::MessageId::derailment_wheels_a)) {
      f = logged(can::encode(can::DerailmentWheelsA{{0.0, 1.5, 0.0, 0.0}, 0}), f.time_ns);
    }
    if (spike && f.id == static_cast<std::uint32_t>(can::MessageId::derailment_status)) {
      f = logged(can::encode(can::DerailmentStatus{monitor::AlertLevel::critical, 1.5, 1, 0, 1.2, 0}), f.time_ns);
    }
    const can::CanFrame out = candump::to_can_frame(f).frame;
    whole.output(out, f.time_ns);
    decimated.output(out, f.time_ns);
  }
  const tools::MonitorRunSeries all = whole.finish();
  const tools::MonitorRunSeries few = decimated.finish();
  ASSERT_EQ(all.rows.size(), 800u);  // short enough to keep every row with the default bound
  EXPECT_LE(few.rows.size(), 100u);
  EXPECT_GE(few.rows.size(), 50u);
  double all_max = 0.0, few_max = 0.0, all_sum_y = 0.0, few_sum_y = 0.0;
  int few_level = 0;
  for (const auto& r : all.rows) all_max = std::max(all_max, r.dq[1]), all_sum_y = std::max(all_sum_y, r.sum_y_kN[0]);
  for (const auto& r : few.rows) {
    few_max = std::max(few_max, r.dq[1]);
    few_sum_y = std::max(few_sum_y, r.sum_y_kN[0]);
    few_level = std::max(few_level, r.level);
  }
  EXPECT_NEAR(all_max, 1.5, 0.0005);
  EXPECT_EQ(few_max, all_max);
  EXPECT_EQ(few_sum_y, all_sum_y);
  EXPECT_EQ(few_level, 3);
  // Distance runs forward through the decimated rows, from the first row's to the last's.
  for (std::size_t i = 1; i < few.rows.size(); ++i) EXPECT_LE(few.rows[i - 1].distance_m, few.rows[i].distance_m) << i;
  EXPECT_EQ(few.rows.front().distance_m, all.rows.front().distance_m);
  EXPECT_EQ(few.rows.back().distance_m, all.rows.back().distance_m);
}
