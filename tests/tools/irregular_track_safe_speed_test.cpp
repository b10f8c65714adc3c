// The safe speed the monitor advises for a class of track, tested the way EN 14363 assesses a
// vehicle: on irregular track of that class, over seeds the map never saw. For each curve and
// class, the built-in map's safe speed (the monitor's caution limits, the map's margin), then
// `derail simulate` at that speed on that class with seeds 1-5 (the map was built from seeds 1001
// on): every wheel's 2 m mean Y/Q must stay below 0.8 and no wheel may lift, in every run. The table
// it prints is the one in docs/criteria.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>

#include "derail/model/physical_constants.hpp"
#include "derail/model/track_input.hpp"
#include "derail/monitor/prediction_ahead.hpp"
#include "derail/tools/simulate_command.hpp"
#include "support/builtin_map.hpp"

namespace derail {
namespace {

struct Curve {
  double radius_m;
  double cant_mm;
};

struct RunResult {
  int status = -1;
  double dq_2m = 0.0;
  double unloading = 0.0;
  long long lift_wheel_ticks = -1;
};

double number_after(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern + R"(\s*([0-9.]+))"))) return -1.0;
  return std::stod(m[1]);
}

RunResult simulate(double speed_kmh, const Curve& c, const std::string& quality, std::uint64_t seed) {
  tools::SimulateOptions o;
  o.speed_kmh = speed_kmh;
  o.radius_m = c.radius_m;
  o.cant_mm = c.cant_mm;
  o.seconds = 40.0;
  o.irregularity.name = quality;
  o.irregularity.seed = seed;
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  RunResult r;
  r.status = tools::run_simulate(o, out, err);
  std::string text;
  std::rewind(out);
  for (int ch; (ch = std::fgetc(out)) != EOF;) text += static_cast<char>(ch);
  std::fclose(out);
  std::fclose(err);
  r.dq_2m = number_after(text, R"(worst Y/Q as a 2 m sliding mean \(the monitor's processing\):)");
  r.unloading = number_after(text, R"(largest wheel unloading dQ/Q:)");
  r.lift_wheel_ticks = static_cast<long long>(number_after(text, R"(wheel lift:)"));
  return r;
}

TEST(IrregularTrackSafeSpeed, AtTheAdvisedSpeedEveryUnseenSeedStaysBelow08In2mMeanWithoutLift) {
  const monitor::CurvingMap& map = test::builtin_curving_map();
  const monitor::PredictionConfig limits;  // the monitor's caution limits
  const Curve curves[] = {{700.0, 100.0}, {1500.0, 150.0}, {3000.0, 160.0}};
  const monitor::TrackQualityCode classes[] = {monitor::kQualityGermanLow, monitor::kQualityGermanHigh};
  std::printf(
      "| curve | class | safe speed (ideal track) | safe speed | worst 2 m-mean Y/Q, seeds 1-5 | worst unloading |\n");
  for (const Curve& c : curves) {
    const double k = 1.0 / c.radius_m;
    const double phi = model::cant_angle_rad(c.cant_mm / 1000.0, k);
    const double ideal_kmh = model::mps_to_kmh(map.safe_speed_mps(k, phi, limits.caution_dq, limits.caution_unloading));
    for (monitor::TrackQualityCode q : classes) {
      ASSERT_TRUE(map.holds(q)) << "the built-in map holds " << monitor::builtin_quality_name(q);
      const double v_kmh =
          model::mps_to_kmh(map.safe_speed_mps(k, phi, limits.caution_dq, limits.caution_unloading, map.pick(q)));
      ASSERT_GT(v_kmh, 0.0);
      EXPECT_LT(v_kmh, ideal_kmh) << "irregular track is never safe faster than ideal track";
      double worst_dq = 0.0, worst_unloading = 0.0;
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const RunResult r = simulate(v_kmh, c, monitor::builtin_quality_name(q), seed);
        SCOPED_TRACE("R " + std::to_string(c.radius_m) + " m, " + monitor::builtin_quality_name(q) + ", seed " +
                     std::to_string(seed) + ", " + std::to_string(v_kmh) + " km/h");
        ASSERT_EQ(r.status, 0) << "the run is valid (no model reset)";
        ASSERT_GE(r.dq_2m, 0.0) << "the summary states the 2 m mean Y/Q";
        EXPECT_LT(r.dq_2m, 0.8);
        EXPECT_EQ(r.lift_wheel_ticks, 0) << "no wheel lifts";
        worst_dq = std::max(worst_dq, r.dq_2m);
        worst_unloading = std::max(worst_unloading, r.unloading);
      }
      std::printf("| R %.0f m / %.0f mm | %s | %.1f km/h | %.1f km/h | %.3f | %.3f |\n", c.radius_m, c.cant_mm,
                  monitor::builtin_quality_name(q), ideal_kmh, v_kmh, worst_dq, worst_unloading);
    }
  }
}

}  // namespace
}  // namespace derail
