// The expectations evaluator on synthetic monitor outputs: pass and fail cases of every kind,
// and the input-to-level-change latency.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "derail/can/message_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/hil/expectations.hpp"
#include "derail/hil/scenario_toml.hpp"

using namespace derail;
using namespace derail::hil;

namespace {

constexpr std::int64_t kT0_ns = 1'000'000'000'000;
constexpr std::int64_t kTick_ns = 5'000'000;

candump::InterfaceName can0() {
  candump::InterfaceName n;
  n.assign("can0");
  return n;
}

// Inputs: one VehicleMotion every 10 ms from t0, for `seconds`.
std::vector<candump::LoggedFrame> inputs(double seconds) {
  std::vector<candump::LoggedFrame> in;
  can::E2eCounter c;
  for (std::int64_t t = 0; t <= static_cast<std::int64_t>(seconds * 1e9); t += 10'000'000) {
    in.push_back(
        candump::from_can_frame(can::encode(can::VehicleMotion{100.0, 0.0, true, c.next()}).frame, kT0_ns + t, can0()));
  }
  return in;
}

struct Tick {
  monitor::AlertLevel level = monitor::AlertLevel::normal;
  double dq = 0.1;
  std::uint16_t flags = 0;
  monitor::AlertReason reason = monitor::AlertReason::dq_now;
  double safe_speed_kmh = 0.0;
};

// Outputs: a DerailmentStatus per 5 ms tick, offset 2 ms after the tick edge (a latency), and a
// DerailmentAlert on every level change and every 100 ms above normal, as the monitor sends them.
std::vector<candump::LoggedFrame> outputs(double seconds, const std::function<Tick(double)>& at) {
  std::vector<candump::LoggedFrame> out;
  can::E2eCounter ds, da;
  monitor::AlertLevel last = monitor::AlertLevel::normal;
  std::int64_t last_alert = -1'000'000'000;
  for (std::int64_t t = 0; t <= static_cast<std::int64_t>(seconds * 1e9); t += kTick_ns) {
    const Tick k = at(static_cast<double>(t) * 1e-9);
    const std::int64_t when = kT0_ns + t + 2'000'000;
    out.push_back(candump::from_can_frame(
        can::encode(can::DerailmentStatus{k.level, k.dq, 0, k.flags, 0.65, ds.next()}).frame, when, can0()));
    if (k.level != last || (k.level != monitor::AlertLevel::normal && t - last_alert >= 100'000'000)) {
      can::DerailmentAlert a{
          k.level, k.dq, 0, k.reason, std::nullopt, k.safe_speed_kmh, monitor::SafeSpeedSource::ahead, da.next()};
      out.push_back(candump::from_can_frame(can::encode(a).frame, when, can0()));
      last_alert = t;
    }
    last = k.level;
  }
  return out;
}

Scenario scenario(const std::string& expect) {
  const ScenarioResult r = parse_scenario(
      "duration_s = 10\n[speed]\nconstant_kmh = 100\n[[route]]\nlength_m = 1000\n" + expect, "t/ev.toml");
  EXPECT_TRUE(r.ok) << r.error;
  return r.scenario;
}

// Caution from 2 s (predicted ahead, safe 245 km/h), warning from 4 s, critical 5..6 s (lift flag).
Tick story(double t) {
  Tick k;
  if (t >= 2.0) k = {monitor::AlertLevel::caution, 0.3, 0, monitor::AlertReason::dq_predicted_ahead, 245.0};
  if (t >= 4.0)
    k = {monitor::AlertLevel::warning, 0.85, monitor::status_flag::flange_contact, monitor::AlertReason::dq_now, 0.0};
  if (t >= 5.0 && t < 6.0)
    k = {monitor::AlertLevel::critical, 1.3, monitor::status_flag::wheel_lift, monitor::AlertReason::wheel_lift, 0.0};
  return k;
}

const Verdict& verdict(const Evaluation& e, const std::string& name) {
  for (const Verdict& v : e.verdicts) {
    if (v.name == name) return v;
  }
  static const Verdict none{"missing", VerdictResult::fail, "", ""};
  ADD_FAILURE() << "no verdict " << name;
  return none;
}

}  // namespace

TEST(Expectations, LevelReachedInsideAndOutsideItsWindow) {
  const Scenario s = scenario(R"(
[[expect.level]]
name = "warning ok"
level = "warning"
earliest_s = 3.9
latest_s = 4.1
[[expect.level]]
name = "critical too late"
level = "critical"
earliest_s = 5.5
latest_s = 7
[[expect.level]]
name = "critical by lift"
level = "critical"
latest_s = 5.1
reason = "wheel_lift"
[[expect.level]]
name = "caution wrong reason"
level = "caution"
reason = "inputs_lost"
[[expect.level]]
name = "caution after 7 s"
level = "caution"
from_s = 7.0
latest_s = 7.1
)");
  const Evaluation e = evaluate(s, inputs(10), outputs(10, story));
  EXPECT_EQ(verdict(e, "outputs").result, VerdictResult::pass);
  EXPECT_EQ(verdict(e, "warning ok").result, VerdictResult::pass) << verdict(e, "warning ok").seen;
  EXPECT_EQ(verdict(e, "warning ok").seen.rfind("first warning at 4.002 s", 0), 0U) << verdict(e, "warning ok").seen;
  EXPECT_EQ(verdict(e, "critical too late").result, VerdictResult::fail);
  EXPECT_EQ(verdict(e, "critical by lift").result, VerdictResult::pass) << verdict(e, "critical by lift").seen;
  EXPECT_EQ(verdict(e, "caution wrong reason").result, VerdictResult::fail);
  // Still warning at 7 s (no clearing in the story): reached at the first status from 7 s on.
  EXPECT_EQ(verdict(e, "caution after 7 s").result, VerdictResult::pass) << verdict(e, "caution after 7 s").seen;
  EXPECT_FALSE(e.passed());
}

TEST(Expectations, NeverReachedFails) {
  const Scenario s = scenario("[[expect.level]]\nlevel = \"critical\"\n");
  const Evaluation e = evaluate(s, inputs(10), outputs(10, [](double) { return Tick{}; }));
  const Verdict& v = verdict(e, "level[0] critical");
  EXPECT_EQ(v.result, VerdictResult::fail);
  EXPECT_EQ(v.seen, "never reached (highest after 0.000 s: normal)");
}

TEST(Expectations, MaxLevelWithLiveBoundAndOfflineOnly) {
  const Scenario s = scenario(R"(
[[expect.max_level]]
name = "quiet before 2 s"
level = "normal"
to_s = 1.99
[[expect.max_level]]
name = "no warning"
level = "caution"
live_level = "warning"
[[expect.max_level]]
name = "caution allowed live"
level = "normal"
from_s = 2
to_s = 3
live_level = "caution"
[[expect.max_level]]
name = "offline only"
level = "normal"
offline_only = true
)");
  const Evaluation off = evaluate(s, inputs(10), outputs(10, story));
  EXPECT_EQ(verdict(off, "quiet before 2 s").result, VerdictResult::pass);
  EXPECT_EQ(verdict(off, "no warning").result, VerdictResult::fail);
  EXPECT_EQ(verdict(off, "no warning").seen.rfind("critical at 5.002 s", 0), 0U) << verdict(off, "no warning").seen;
  EXPECT_EQ(verdict(off, "caution allowed live").result, VerdictResult::fail);
  EXPECT_EQ(verdict(off, "offline only").result, VerdictResult::fail);
  const Evaluation live = evaluate(s, inputs(10), outputs(10, story), {.live = true});
  // The caution of 2..3 s is a prediction, not stale inputs: not excused live either.
  EXPECT_EQ(verdict(live, "caution allowed live").result, VerdictResult::fail);
  EXPECT_EQ(verdict(live, "no warning").result, VerdictResult::fail);  // critical > warning
  EXPECT_EQ(verdict(live, "offline only").result, VerdictResult::skipped);
}

TEST(Expectations, LiveBoundExcusesOnlyInputsLost) {
  const Scenario s = scenario("[[expect.max_level]]\nname = \"quiet\"\nlevel = \"normal\"\nlive_level = \"caution\"\n");
  // A stall: caution "inputs lost" from 3 to 4 s.
  const auto stall = [](double t) {
    Tick k;
    if (t >= 3.0 && t < 4.0)
      k = {monitor::AlertLevel::caution, 0.1, monitor::status_flag::speed_input_stale,
           monitor::AlertReason::inputs_lost, 0.0};
    return k;
  };
  EXPECT_EQ(verdict(evaluate(s, inputs(10), outputs(10, stall)), "quiet").result, VerdictResult::fail);
  const Evaluation live = evaluate(s, inputs(10), outputs(10, stall), {.live = true});
  EXPECT_EQ(verdict(live, "quiet").result, VerdictResult::pass) << verdict(live, "quiet").seen;
  EXPECT_EQ(verdict(live, "quiet").seen, "above normal only for inputs lost, in 200 of 2000 frames");
  // The change to "inputs lost" is not a latency; the change back to normal at 4 s is (DS + DA).
  EXPECT_EQ(live.latency.count, 2U);
  EXPECT_NEAR(live.latency.max_ms, 2.0, 1e-6);
}

TEST(Expectations, DqPeakRange) {
  const Scenario s = scenario(R"(
[[expect.dq_max]]
name = "peak in the critical phase"
from_s = 4.5
to_s = 6.5
at_least = 1.25
at_most = 1.35
[[expect.dq_max]]
name = "too low a ceiling"
at_most = 1.0
[[expect.dq_max]]
name = "empty window"
from_s = 20
to_s = 30
at_most = 1.0
)");
  const Evaluation e = evaluate(s, inputs(10), outputs(10, story));
  EXPECT_EQ(verdict(e, "peak in the critical phase").result, VerdictResult::pass)
      << verdict(e, "peak in the critical phase").seen;
  EXPECT_EQ(verdict(e, "too low a ceiling").result, VerdictResult::fail);
  EXPECT_EQ(verdict(e, "too low a ceiling").seen.rfind("peak 1.3000 at 5.002 s", 0), 0U)
      << verdict(e, "too low a ceiling").seen;
  EXPECT_EQ(verdict(e, "empty window").seen, "no DerailmentStatus frame in the window");
}

TEST(Expectations, FlagsPresentAndAbsent) {
  const Scenario s = scenario(R"(
[[expect.flag]]
name = "lift in 5..6"
flag = "wheel_lift"
from_s = 5
to_s = 6
[[expect.flag]]
name = "no lift after"
flag = "wheel_lift"
present = false
from_s = 6.1
[[expect.flag]]
name = "no lift at all"
flag = "wheel_lift"
present = false
[[expect.flag]]
name = "rejects"
flag = "frames_rejected_last_second"
)");
  const Evaluation e = evaluate(s, inputs(10), outputs(10, story));
  EXPECT_EQ(verdict(e, "lift in 5..6").result, VerdictResult::pass);
  EXPECT_EQ(verdict(e, "no lift after").result, VerdictResult::pass);
  EXPECT_EQ(verdict(e, "no lift at all").result, VerdictResult::fail);
  EXPECT_EQ(verdict(e, "rejects").result, VerdictResult::fail);
}

TEST(Expectations, SafeSpeedOfPredictedAlerts) {
  const Scenario s = scenario(R"(
[[expect.safe_speed]]
name = "ok"
to_s = 3.9
at_least_kmh = 240
at_most_kmh = 250
[[expect.safe_speed]]
name = "too narrow"
to_s = 3.9
at_least_kmh = 246
[[expect.safe_speed]]
name = "none in window"
to_s = 1.9
)");
  const Evaluation e = evaluate(s, inputs(10), outputs(10, story));
  EXPECT_EQ(verdict(e, "ok").result, VerdictResult::pass) << verdict(e, "ok").seen;
  EXPECT_EQ(verdict(e, "too narrow").result, VerdictResult::fail);
  EXPECT_EQ(verdict(e, "none in window").result, VerdictResult::fail);
}

TEST(Expectations, CorruptOutputFramesFail) {
  auto out = outputs(10, story);
  out[10].data[0] ^= 0xFF;  // a DerailmentStatus with a bad CRC
  const Evaluation e = evaluate(scenario(""), inputs(10), out);
  EXPECT_EQ(verdict(e, "outputs").result, VerdictResult::fail);
  EXPECT_EQ(e.timeline.rejected_frames, 1U);
}

TEST(Expectations, LatencyFromTheLastInputToTheLevelChange_ms) {
  // Level changes at 2, 4, 5 and 6 s, each 2 ms after an input frame at the tick edge: DS and DA
  // changes, 8 in all, all 2 ms.
  const Evaluation e = evaluate(scenario(""), inputs(10), outputs(10, story));
  EXPECT_EQ(e.latency.count, 8U);
  EXPECT_NEAR(e.latency.p50_ms, 2.0, 1e-6);
  EXPECT_NEAR(e.latency.max_ms, 2.0, 1e-6);
}

namespace {

// What one 5 ms tick of a synthetic monitor loop does for expect.period.
struct Pace {
  bool missed = false;  // an overrun: the tick did not run (no frame, MonitorHealth's counter +1)
  bool lost = false;    // it ran, but its DerailmentStatus never reached the bus (no overrun)
};

// A DerailmentStatus per tick (2 ms after its edge) unless missed or lost, and a MonitorHealth
// every second (200 ticks) carrying the overruns so far.
std::vector<candump::LoggedFrame> paced_outputs(double seconds, const std::function<Pace(std::int64_t tick)>& at) {
  std::vector<candump::LoggedFrame> out;
  can::E2eCounter ds, mh;
  std::uint32_t overruns = 0;
  for (std::int64_t k = 0; k * kTick_ns <= static_cast<std::int64_t>(seconds * 1e9); ++k) {
    const Pace p = at(k);
    const std::int64_t when = kT0_ns + k * kTick_ns + 2'000'000;
    if (p.missed) ++overruns;
    if (!p.missed && !p.lost) {
      out.push_back(candump::from_can_frame(
          can::encode(can::DerailmentStatus{monitor::AlertLevel::normal, 0.1, 0, 0, 0.65, ds.next()}).frame, when,
          can0()));
    }
    if (k % 200 == 0) {
      out.push_back(
          candump::from_can_frame(can::encode(can::MonitorHealth{overruns, 100, 0, mh.next()}).frame, when, can0()));
    }
  }
  return out;
}

// Storm 3..6 s against the quiet 7..10 s: the defaults (rate >= 0.9 x the reference's, overruns/s
// <= 1.5 x the reference's + 2), a floor of 150 Hz.
const char* const kPeriod = R"(
[[expect.period]]
name = "period"
from_s = 3
to_s = 6
reference_from_s = 7
reference_to_s = 10
min_rate_hz = 150
)";

bool in_storm(std::int64_t tick) { return tick >= 600 && tick < 1200; }

}  // namespace

TEST(Expectations, PeriodKeptOfflineIsExactly200Hz) {
  const Evaluation e = evaluate(scenario(kPeriod), inputs(10), paced_outputs(10, [](std::int64_t) { return Pace{}; }));
  const Verdict& v = verdict(e, "period");
  EXPECT_EQ(v.result, VerdictResult::pass) << v.seen;
  EXPECT_NE(v.seen.find("600 DerailmentStatus = 200.00 Hz, overruns +0 in 3 MonitorHealth"), std::string::npos)
      << v.seen;
}

TEST(Expectations, PeriodKeptLiveRelativeToTheReference_2OverrunsPerS) {
  // A loaded host misses one tick in 100 everywhere: 198 Hz and 2 overruns/s in both windows.
  const auto uml = [](std::int64_t k) { return Pace{k % 100 == 0, false}; };
  const Evaluation live = evaluate(scenario(kPeriod), inputs(10), paced_outputs(10, uml), {.live = true});
  EXPECT_EQ(verdict(live, "period").result, VerdictResult::pass) << verdict(live, "period").seen;
  EXPECT_NE(
      verdict(live, "period").seen.find("594 DerailmentStatus = 198.00 Hz, overruns +4 in 3 MonitorHealth = 2.00/s"),
      std::string::npos)
      << verdict(live, "period").seen;
  // Offline the replay ticks exactly: 198 Hz is 1 % off 200 Hz, beyond the 0.5 %.
  const Evaluation off = evaluate(scenario(kPeriod), inputs(10), paced_outputs(10, uml));
  EXPECT_EQ(verdict(off, "period").result, VerdictResult::fail);
  EXPECT_NE(verdict(off, "period").seen.find("offline rate off"), std::string::npos) << verdict(off, "period").seen;
}

TEST(Expectations, PeriodFailsOnARateDropWithoutOverruns_160Hz) {
  // Every 5th status frame of the storm lost: 160 Hz, above the 150 Hz floor but below 0.9 x 200.
  const auto lossy = [](std::int64_t k) { return Pace{false, in_storm(k) && k % 5 == 0}; };
  const Evaluation live = evaluate(scenario(kPeriod), inputs(10), paced_outputs(10, lossy), {.live = true});
  const Verdict& v = verdict(live, "period");
  EXPECT_EQ(v.result, VerdictResult::fail);
  EXPECT_NE(v.seen.find("= 160.00 Hz"), std::string::npos) << v.seen;
  EXPECT_NE(v.seen.find(": rate dropped against the reference"), std::string::npos) << v.seen;
  EXPECT_EQ(v.seen.find("overruns grew"), std::string::npos) << v.seen;
}

TEST(Expectations, PeriodFailsOnOverrunGrowth_20PerSAgainst2) {
  // Quiet: one tick in 100 missed (2/s); storm: one in 10 (20/s > 1.5 x 2 + 2). The rate, 180 Hz,
  // stays within 0.9 x 198 Hz: only the overruns show it.
  const auto starved = [](std::int64_t k) { return Pace{in_storm(k) ? k % 10 == 0 : k % 100 == 0, false}; };
  const Evaluation live = evaluate(scenario(kPeriod), inputs(10), paced_outputs(10, starved), {.live = true});
  const Verdict& v = verdict(live, "period");
  EXPECT_EQ(v.result, VerdictResult::fail);
  EXPECT_NE(v.seen.find("overruns +40 in 3 MonitorHealth = 20.00/s"), std::string::npos) << v.seen;
  EXPECT_NE(v.seen.find(": overruns grew against the reference"), std::string::npos) << v.seen;
  EXPECT_EQ(v.seen.find("rate dropped"), std::string::npos) << v.seen;
}

TEST(Expectations, PeriodWithoutHealthFramesFails) {
  const Evaluation e = evaluate(scenario(kPeriod), inputs(10), outputs(10, [](double) { return Tick{}; }));
  const Verdict& v = verdict(e, "period");
  EXPECT_EQ(v.result, VerdictResult::fail);
  EXPECT_NE(v.seen.find("fewer than 2 MonitorHealth frames"), std::string::npos) << v.seen;
}

namespace {
// Outputs with DerailmentCriteriaA frames: track shift exceeded from 3 s, the EN Y/Q criterion
// from 6 s; DS_DqMax 0.4 until 5 s, then 0.9.
std::vector<candump::LoggedFrame> criteria_outputs() {
  std::vector<candump::LoggedFrame> out = outputs(10, [](double t) {
    Tick k;
    k.dq = t < 5.0 ? 0.4 : 0.9;
    return k;
  });
  can::E2eCounter ca;
  for (std::int64_t t = 0; t <= 10'000'000'000; t += kTick_ns) {
    const double ts = static_cast<double>(t) * 1e-9;
    std::uint8_t bits = 0;
    if (ts >= 3.0) bits |= monitor::criterion_bit(monitor::Criterion::en14363_track_shift);
    if (ts >= 6.0) bits |= monitor::criterion_bit(monitor::Criterion::en14363_wheel_dq);
    out.push_back(
        candump::from_can_frame(can::encode(can::DerailmentCriteriaA{bits, 0.4, 0.4, 0.4, 0.2, ca.next()}).frame,
                                kT0_ns + t + 2'000'000, can0()));
  }
  return out;
}
}  // namespace

TEST(Expectations, CriterionFirstExceedanceItsOrderAndTheYqBeforeIt) {
  const Scenario s = scenario(R"(
[[expect.criterion]]
name = "track shift first"
criterion = "en14363_track_shift"
earliest_s = 2.9
latest_s = 3.1
first = true
dq_below = 0.65
[[expect.criterion]]
name = "Y/Q criterion first"
criterion = "en14363_wheel_dq"
first = true
[[expect.criterion]]
name = "Y/Q below 0.65 until the Y/Q criterion"
criterion = "en14363_wheel_dq"
dq_below = 0.65
[[expect.criterion]]
name = "no FRA truck side"
criterion = "fra_truck_side_lv"
present = false
[[expect.criterion]]
name = "no EN Y/Q before 5 s"
criterion = "en14363_wheel_dq"
present = false
to_s = 5.0
[[expect.criterion]]
name = "no EN Y/Q at all"
criterion = "en14363_wheel_dq"
present = false
)");
  const Evaluation e = evaluate(s, inputs(10), criteria_outputs());
  EXPECT_EQ(verdict(e, "track shift first").result, VerdictResult::pass) << verdict(e, "track shift first").seen;
  EXPECT_EQ(verdict(e, "track shift first").seen.rfind("first exceeded at 3.002 s", 0), 0U)
      << verdict(e, "track shift first").seen;
  EXPECT_EQ(verdict(e, "Y/Q criterion first").result, VerdictResult::fail);  // the track shift came before it
  EXPECT_NE(verdict(e, "Y/Q criterion first").seen.find("EN 14363 track shift"), std::string::npos);
  EXPECT_EQ(verdict(e, "Y/Q below 0.65 until the Y/Q criterion").result, VerdictResult::fail);  // 0.9 from 5 s
  EXPECT_EQ(verdict(e, "no FRA truck side").result, VerdictResult::pass);
  EXPECT_EQ(verdict(e, "no EN Y/Q before 5 s").result, VerdictResult::pass);
  EXPECT_EQ(verdict(e, "no EN Y/Q at all").result, VerdictResult::fail);
}

TEST(Expectations, CriterionWithoutCriteriaFramesFails) {
  const Scenario s = scenario("[[expect.criterion]]\ncriterion = \"fra_wheel_lv\"\npresent = false\n");
  const Evaluation e = evaluate(s, inputs(10), outputs(10, story));
  EXPECT_EQ(verdict(e, "criterion[0] no fra_wheel_lv").result, VerdictResult::fail);
  EXPECT_EQ(verdict(e, "criterion[0] no fra_wheel_lv").seen, "no DerailmentCriteriaA frame in the window");
}
