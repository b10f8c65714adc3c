// The input generator: rates, E2E, transitions, determinism, jitter, and every fault visible in
// the frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "derail/can/input_decoder.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/can/signal_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/hil/input_generator.hpp"
#include "derail/hil/scenario_toml.hpp"

using namespace derail;
using namespace derail::hil;

namespace {

Scenario scenario(const std::string& extra, double duration_s = 10.0) {
  // Root keys of `extra` come before any table.
  const std::string text = "duration_s = " + std::to_string(duration_s) + "\n" + extra +
                           "\n[speed]\nconstant_kmh = 180\n[[route]]\nlength_m = 100000\n";
  const ScenarioResult r = parse_scenario(text, "t/gen.toml");
  EXPECT_TRUE(r.ok) << r.error;
  return r.scenario;
}

GeneratedInputs generate(const Scenario& s) {
  GenerateResult g = generate_inputs(s);
  EXPECT_TRUE(g.ok) << g.error;
  return g.inputs;
}

double t_s(const candump::LoggedFrame& f) { return static_cast<double>(f.time_ns - kGeneratedStart_ns) * 1e-9; }

std::size_t count_id(const std::vector<candump::LoggedFrame>& fs, std::uint32_t id, double from_s = -1,
                     double to_s = 1e9) {
  return static_cast<std::size_t>(std::count_if(fs.begin(), fs.end(), [&](const candump::LoggedFrame& f) {
    return f.kind == candump::FrameKind::data && f.id == id && t_s(f) >= from_s && t_s(f) < to_s;
  }));
}

constexpr std::uint32_t kVm = 0x110, kTg = 0x120, kTp = 0x121;

// Feeds every frame to the monitor's decoder; returns it for its counts.
can::InputDecoder decode_all(const std::vector<candump::LoggedFrame>& fs) {
  can::InputDecoder d;
  can::InputFrames state;
  for (const auto& f : fs) {
    const auto c = candump::to_can_frame(f);
    if (c.ok()) d.decode(c.frame, state);
  }
  return d;
}

}  // namespace

TEST(InputGenerator, DefaultRatesOverTenSeconds) {
  const GeneratedInputs in = generate(scenario(""));
  EXPECT_EQ(count_id(in.frames, kVm), 1001U);  // 0, 10 ms, ..., 10 s
  EXPECT_EQ(count_id(in.frames, kTg), 200U);   // 1 ms, 51 ms, ..., 9.951 s
  EXPECT_EQ(count_id(in.frames, kTp), 100U);
  EXPECT_EQ(in.frames.front().time_ns, kGeneratedStart_ns);  // scenario time 0 = first frame
  EXPECT_TRUE(std::is_sorted(in.frames.begin(), in.frames.end(),
                             [](const auto& a, const auto& b) { return a.time_ns < b.time_ns; }));
}

TEST(InputGenerator, ConfiguredRates) {
  const GeneratedInputs in =
      generate(scenario("[rates]\nvehicle_motion_hz = 50\ntrack_geometry_hz = 10\ntrack_preview_hz = 2\n"));
  EXPECT_EQ(count_id(in.frames, kVm), 501U);
  EXPECT_EQ(count_id(in.frames, kTg), 100U);
  EXPECT_EQ(count_id(in.frames, kTp), 20U);
}

TEST(InputGenerator, EveryFrameIsE2eCorrectWithoutFaults) {
  const GeneratedInputs in = generate(scenario(""));
  const can::InputDecoder d = decode_all(in.frames);
  EXPECT_EQ(d.total_reject_count(), 0U);
  EXPECT_EQ(d.motion_receiver().lost_frame_count(), 0U);
  EXPECT_EQ(d.motion_receiver().accepted_count(), 1001U);
}

TEST(InputGenerator, SpeedAndDistanceFollowTheProfile) {
  // 0 -> 36 km/h (10 m/s) in 10 s, 1 m/s^2: VM speed at 5 s is 18 km/h, and the preview counts
  // down the distance to a curve at 40 m (s = t^2 / 2: 18 m at 6 s).
  const std::string text =
      "duration_s = 10\n[speed]\npoints = [[0, 0], [10, 36]]\n[[route]]\nlength_m = 40\n"
      "[[route]]\nlength_m = 1000\nradius_m = 1000\n";
  const ScenarioResult r = parse_scenario(text, "t/gen.toml");
  ASSERT_TRUE(r.ok) << r.error;
  const GeneratedInputs in = generate(r.scenario);
  for (const auto& f : in.frames) {
    const auto c = candump::to_can_frame(f);
    can::E2eReceiver rx;
    if (f.id == kVm && std::abs(t_s(f) - 5.0) < 1e-9) {
      can::VehicleMotion m;
      ASSERT_TRUE(can::decode(c.frame, rx, m).accepted());
      EXPECT_NEAR(m.speed_kmh, 18.0, 0.01);
      EXPECT_NEAR(m.accel_mps2, 1.0, 0.001);
    }
    if (f.id == kTp && std::abs(t_s(f) - 6.002) < 1e-9) {
      can::TrackPreview p;
      ASSERT_TRUE(can::decode(c.frame, rx, p).accepted());
      EXPECT_NEAR(p.distance_m, 40.0 - 0.5 * 6.002 * 6.002, 0.5);  // TP_DistanceM step 0.5 m
      EXPECT_NEAR(p.curvature_per_m, 1e-3, 1e-7);
    }
  }
}

TEST(InputGenerator, GeometryRampsLinearlyThroughTransitions) {
  // 36 km/h = 10 m/s: the curve's 200 m entry transition, 100..300 m, is crossed from 10 s to
  // 30 s; curvature and cant are halfway at 20 s.
  const std::string text =
      "duration_s = 40\n[speed]\nconstant_kmh = 36\n[[route]]\nlength_m = 100\n"
      "[[route]]\nlength_m = 1000\nradius_m = 1000\ncant_mm = 100\nentry_transition_m = 200\n";
  const ScenarioResult r = parse_scenario(text, "t/gen.toml");
  ASSERT_TRUE(r.ok) << r.error;
  const GeneratedInputs in = generate(r.scenario);
  int checked = 0;
  for (const auto& f : in.frames) {
    if (f.id != kTg) continue;
    can::E2eReceiver rx;
    can::TrackGeometry g;
    ASSERT_TRUE(can::decode(candump::to_can_frame(f).frame, rx, g).accepted());
    const double s = 10.0 * t_s(f);
    const double u = std::clamp((s - 100.0) / 200.0, 0.0, 1.0);
    EXPECT_NEAR(g.curvature_per_m, u * 1e-3, 2e-7) << "at " << s << " m";
    EXPECT_NEAR(g.cant_mm, u * 100.0, 0.01) << "at " << s << " m";
    ++checked;
  }
  EXPECT_EQ(checked, 800);
}

TEST(InputGenerator, SameScenarioSameBytesAndSeededJitter) {
  const Scenario s = scenario("jitter_ms = 2.0\nseed = 5\n[irregularity]\nspectrum = \"german-low\"\n");
  const GeneratedInputs a = generate(s), b = generate(s);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_TRUE(a.frames == b.frames);
  Scenario other = s;
  other.seed = 6;
  EXPECT_FALSE(generate(other).frames == a.frames);
  // Jitter only delays, by less than jitter_ms; the first frame is not jittered.
  const GeneratedInputs plain = generate(scenario("[irregularity]\nspectrum = \"german-low\"\n"));
  ASSERT_EQ(plain.frames.size(), a.frames.size());
  EXPECT_EQ(a.frames.front().time_ns, kGeneratedStart_ns);
  std::vector<std::int64_t> nominal, jittered;
  for (const auto& f : plain.frames) nominal.push_back(f.time_ns);
  for (const auto& f : a.frames) jittered.push_back(f.time_ns);
  std::sort(nominal.begin(), nominal.end());
  std::sort(jittered.begin(), jittered.end());
  std::int64_t max_shift = 0;
  for (std::size_t i = 0; i < nominal.size(); ++i) max_shift = std::max(max_shift, std::abs(jittered[i] - nominal[i]));
  EXPECT_GT(max_shift, 0);
  EXPECT_LT(max_shift, 2'000'000);
}

TEST(InputGenerator, IrregularityShowsAsSmallMeasuredCurvature) {
  const GeneratedInputs in = generate(scenario("[irregularity]\nspectrum = \"german-high\"\nseed = 2\n"));
  double max_abs = 0.0;
  for (const auto& f : in.frames) {
    if (f.id != kTg) continue;
    can::E2eReceiver rx;
    can::TrackGeometry g;
    ASSERT_TRUE(can::decode(candump::to_can_frame(f).frame, rx, g).accepted());
    max_abs = std::max(max_abs, std::abs(g.curvature_per_m));
  }
  // Alignment of a few mm over a 10 m chord: 1e-6..1e-4 1/m (R = 6000 m is 1.7e-4).
  EXPECT_GT(max_abs, 1e-6);
  EXPECT_LT(max_abs, 2e-4);
}

TEST(InputGenerator, DropRemovesFramesAndTheCounterShowsTheGap) {
  const GeneratedInputs in = generate(
      scenario("[[fault]]\nkind = \"drop\"\nmessage = \"VehicleMotion\"\nstart_s = 2\nend_s = 3\nevery_n = 2\n"));
  EXPECT_EQ(count_id(in.frames, kVm, 2.0, 3.0), 50U);  // every second frame of 100
  EXPECT_EQ(count_id(in.frames, kTg, 2.0, 3.0), 20U);
  const can::InputDecoder d = decode_all(in.frames);
  EXPECT_EQ(d.motion_receiver().lost_frame_count(), 50U);
  EXPECT_EQ(d.total_reject_count(), 0U);
}

TEST(InputGenerator, StaleStopsTheMessageAndItsCounter) {
  const GeneratedInputs in =
      generate(scenario("[[fault]]\nkind = \"stale\"\nmessage = \"TrackGeometry\"\nstart_s = 2\nend_s = 4\n"));
  EXPECT_EQ(count_id(in.frames, kTg, 2.0, 4.0), 0U);
  const can::InputDecoder d = decode_all(in.frames);
  EXPECT_EQ(d.geometry_receiver().lost_frame_count(), 0U);  // the sender was silent, not lossy
  EXPECT_EQ(d.total_reject_count(), 0U);
}

TEST(InputGenerator, CrcCorruptsTheWindowOrAddsAStorm) {
  const GeneratedInputs own =
      generate(scenario("[[fault]]\nkind = \"crc\"\nmessage = \"VehicleMotion\"\nstart_s = 1\nend_s = 2\n"));
  EXPECT_EQ(decode_all(own.frames).motion_receiver().reject_count(can::RejectReason::crc_mismatch), 100U);
  const GeneratedInputs storm =
      generate(scenario("[[fault]]\nkind = \"crc\"\nmessage = [\"VehicleMotion\", \"TrackGeometry\"]\nstart_s = "
                        "1\nend_s = 2\nrate_hz = 10000\n"));
  const can::InputDecoder d = decode_all(storm.frames);
  EXPECT_EQ(d.motion_receiver().reject_count(can::RejectReason::crc_mismatch), 5000U);
  EXPECT_EQ(d.geometry_receiver().reject_count(can::RejectReason::crc_mismatch), 5000U);
  EXPECT_EQ(d.motion_receiver().accepted_count(), 1001U);  // the good frames are all still there
}

TEST(InputGenerator, CounterFreezeAndJump) {
  const GeneratedInputs frozen =
      generate(scenario("[[fault]]\nkind = \"freeze_counter\"\nmessage = \"VehicleMotion\"\nstart_s = 1\nend_s = 2\n"));
  EXPECT_EQ(decode_all(frozen.frames).motion_receiver().reject_count(can::RejectReason::counter_repeated), 99U);
  const GeneratedInputs jumped =
      generate(scenario("[[fault]]\nkind = \"jump_counter\"\nmessage = \"TrackPreview\"\nstart_s = 1\njump = 6\n"));
  const can::InputDecoder d = decode_all(jumped.frames);
  EXPECT_EQ(d.preview_receiver().reject_count(can::RejectReason::counter_skipped), 1U);
  EXPECT_EQ(d.preview_receiver().accepted_count(), 99U);
}

TEST(InputGenerator, OutOfRangeWritesTheRawValueWithAValidCrc) {
  const GeneratedInputs in =
      generate(scenario("[[fault]]\nkind = \"out_of_range\"\nmessage = \"VehicleMotion\"\nsignal = "
                        "\"VM_SpeedKmh\"\nraw = 65000\nstart_s = 1\nend_s = 1.5\n"));
  int seen = 0;
  for (const auto& f : in.frames) {
    if (f.id != kVm || t_s(f) < 1.0 || t_s(f) >= 1.5) continue;
    can::E2eReceiver rx;
    can::VehicleMotion m;
    ASSERT_TRUE(can::decode(candump::to_can_frame(f).frame, rx, m).accepted());
    EXPECT_NEAR(m.speed_kmh, 650.0, 1e-9);
    ++seen;
  }
  EXPECT_EQ(seen, 50);
}

TEST(InputGenerator, UnknownIdsAtTheirRate) {
  const GeneratedInputs in = generate(
      scenario("[[fault]]\nkind = \"unknown_ids\"\nids = [0x300, 0x7FF]\nrate_hz = 1000\nstart_s = 2\nend_s = 3\n"));
  EXPECT_EQ(count_id(in.frames, 0x300) + count_id(in.frames, 0x7FF), 1000U);
  EXPECT_EQ(count_id(in.frames, 0x300), 500U);
  EXPECT_EQ(decode_all(in.frames).unknown_id_count(), 1000U);
}

TEST(InputGenerator, BusOffAndRestartAreSocketCanErrorFrames) {
  const GeneratedInputs in =
      generate(scenario("[[fault]]\nkind = \"bus_off\"\nstart_s = 2\n[[fault]]\nkind = \"restart\"\nstart_s = 3\n"));
  std::vector<candump::LoggedFrame> errors;
  for (const auto& f : in.frames) {
    if (f.kind == candump::FrameKind::error) errors.push_back(f);
  }
  ASSERT_EQ(errors.size(), 2U);
  EXPECT_EQ(candump::socketcan_id(errors[0]), 0x20000040U);
  EXPECT_DOUBLE_EQ(t_s(errors[0]), 2.0);
  EXPECT_EQ(candump::socketcan_id(errors[1]), 0x20000100U);
  EXPECT_EQ(errors[1].len, 8);
}

TEST(InputGenerator, InterfaceDownUpAreBusActionsNotFrames) {
  const GeneratedInputs in = generate(
      scenario("[[fault]]\nkind = \"iface_down\"\nstart_s = 2\n[[fault]]\nkind = \"iface_up\"\nstart_s = 2.5\n"));
  ASSERT_EQ(in.actions.size(), 2U);
  EXPECT_EQ(in.actions[0].kind, BusActionKind::iface_down);
  EXPECT_EQ(in.actions[0].time_ns, kGeneratedStart_ns + 2'000'000'000);
  EXPECT_EQ(in.actions[1].kind, BusActionKind::iface_up);
  EXPECT_EQ(count_id(in.frames, kVm, 2.0, 2.5), 50U);  // still in the log
  const auto offline = without_interface_down(in.frames, in.actions);
  EXPECT_EQ(count_id(offline, kVm, 2.0, 2.5), 0U);
  EXPECT_EQ(count_id(offline, kVm, 2.5, 3.0), 50U);
}

// A scenario built in code, past the limits the reader enforces: generate_inputs() refuses one
// over kMaxGeneratedFrames itself, and a vanishing storm rate does not overflow its period.
TEST(InputGenerator, AScenarioOverTheFrameLimitIsRefusedAndATinyStormRateMakesOneFrame) {
  Scenario s = scenario("");
  s.duration_s = 1e5;  // 13 million frames at the default rates
  EXPECT_GT(generated_frame_bound(s), kMaxGeneratedFrames);
  const GenerateResult g = generate_inputs(s);
  EXPECT_FALSE(g.ok);
  EXPECT_NE(g.error.find("more than the 1000000 a scenario may generate"), std::string::npos) << g.error;
  EXPECT_TRUE(g.inputs.frames.empty());

  Scenario storm = scenario("[[fault]]\nkind = \"unknown_ids\"\nids = [0x300]\nrate_hz = 1\nstart_s = 2\nend_s = 3\n");
  storm.faults[0].rate_hz = 1e-20;  // under the reader's floor: a period of 4e18 ns, not an overflow to 1 ns
  EXPECT_LE(generated_frame_bound(storm), 1400U);
  const GeneratedInputs in = generate(storm);
  EXPECT_EQ(count_id(in.frames, 0x300), 0U);  // half a period in: past the window
  EXPECT_EQ(in.frames.size(), 1001U + 200U + 100U);
}

// The bound is exact for the periodic frames, and an upper bound with storms.
TEST(InputGenerator, TheFrameBoundHoldsForTheScenarios) {
  const Scenario plain = scenario("");
  EXPECT_EQ(periodic_frame_bound(plain), 1001U + 200U + 100U);
  EXPECT_EQ(generate(plain).frames.size(), periodic_frame_bound(plain));
  const Scenario storm = scenario(
      "[[fault]]\nkind = \"crc\"\nmessage = [\"VehicleMotion\", \"TrackGeometry\"]\nstart_s = 1\nend_s = 2\nrate_hz = "
      "10000\n");
  const std::size_t n = generate(storm).frames.size();
  EXPECT_LE(n, generated_frame_bound(storm));
  EXPECT_GE(n + 2, generated_frame_bound(storm));
}
