// Soak: the whole monitor, as `derail replay` builds it (default configuration, curving
// map for the prediction ahead), over 10 minutes of simulated time (120 000 ticks) of looped
// recorded routes with faults (looped_route.hpp), run as fast as the CPU goes (3 minutes in
// sanitizer builds, where malloc is ASan's and allocations are not counted). Checks: nothing
// allocates after start-up, the resident memory does not grow between minute 1 and the end, the
// counters add up exactly, every output is finite, and the route reached every alert level.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/linux_port/monitor_setup.hpp"
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/curving_map.hpp"
#include "looped_route.hpp"
#include "process_memory.hpp"
#if DERAIL_SOAK_COUNTS_ALLOCATIONS
#include "support/alloc_guard.hpp"
#endif

using namespace derail;

namespace {

constexpr std::int64_t kTick_ns = 5'000'000;
constexpr long kTicksPerMinute = 12'000;
#if DERAIL_SANITIZE
// Sanitized Debug ticks are ~50x slower (10 minutes took ~3 CPU minutes here): 3 minutes, more
// than one whole lap, keeps CI reasonable; the release build runs the full 10.
constexpr int kMinutes = 3;
#else
constexpr int kMinutes = 10;
#endif
constexpr long kTicks = kTicksPerMinute * kMinutes;
constexpr std::int64_t kStart_ns = 1'000'000'000;
constexpr std::int64_t kSilence_ns = 3'000'000'000;  // > 2 s: speed untrusted, at least a warning
// Growth allowed between minute 1 and the end. Anonymous memory (heap, stacks) is what a leak or
// a growing buffer shows in; one page either way is the kernel's accounting, not ours.
constexpr std::int64_t kRssAnonGrowthTolerance_kB = 8;
// All resident memory also counts file-backed code pages, which fault in when a code path first
// runs (a fault first seen after minute 1): a small allowance for that.
constexpr std::int64_t kVmRssGrowthTolerance_kB = 64;

bool report_is_finite(const monitor::TickReport& r) {
  bool ok = std::isfinite(r.speed_mps) && std::isfinite(r.distance_m) && std::isfinite(r.curvature_per_m) &&
            std::isfinite(r.dq_processed_max) && std::isfinite(r.unloading_max) && std::isfinite(r.alert.value);
  if (r.predicted_valid)
    ok = ok && std::isfinite(r.predicted_dq) && std::isfinite(r.safe_speed_kmh) && std::isfinite(r.time_to_curve_s);
  return ok;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(MonitorSoak, LoopedRoutesAtFullSpeedAllocateNothingAndKeepTheirMemory) {
  // Start-up, as `derail replay` does it.
  const auto startup_t0 = std::chrono::steady_clock::now();
  const linux_port::MonitorSetupResult setup = linux_port::set_up_monitor("", "");
  ASSERT_TRUE(setup.ok) << setup.error;
  ASSERT_TRUE(setup.setup.map) << "the defaults predict, with the built-in map";
  auto m = std::make_unique<monitor::CanMonitor>(setup.setup.settings, setup.setup.map.get());
  const std::string dir = std::string(DERAIL_SOURCE_DIR) + "/tests/golden/replay/";
  const test::LapLoad load =
      test::load_lap({dir + "straight_cruise_300.in.log", dir + "curve_within_limits_250.in.log",
                      dir + "overspeed_into_curve_300.in.log", dir + "safe_speed_into_curve_german_low.in.log"},
                     kSilence_ns);
  ASSERT_TRUE(load.error.empty()) << load.error;
  test::LoopedRouteSender sender(load.lap, kStart_ns);
  const double startup_s = seconds_since(startup_t0);

  std::array<test::ProcessMemory, kMinutes + 1> memory{};  // [0] after start-up, [i] after minute i
  static_assert(kMinutes >= 2, "growth is measured from minute 1 to the end");
  memory[0] = test::read_process_memory();
  monitor::TickFrames out;
  monitor::RuntimeStatus runtime;
  std::uint64_t frames_out = 0, alert_frames = 0, health_frames = 0, limits_frames = 0, non_finite_ticks = 0,
                bad_frame_counts = 0, repeated_limits = 0, rejected_limits = 0, quality_frames = 0;
  // The last DerailmentLimits received, as the bus carries it (its E2E counter set to 0).
  can::E2eReceiver limits_receiver;
  can::DerailmentLimits last_limits;
  std::int64_t last_limits_ns = -1;
  std::array<std::uint64_t, 4> ticks_at_level{};
  std::size_t allocations = 0;
  const auto run_t0 = std::chrono::steady_clock::now();
  {
#if DERAIL_SOAK_COUNTS_ALLOCATIONS
    test::AllocGuard guard;
#endif
    for (long k = 0; k < kTicks; ++k) {
      const std::int64_t now_ns = kStart_ns + k * kTick_ns;
      sender.send_due(*m, now_ns);
      runtime.can_degraded = sender.can_degraded(now_ns);
      m->set_runtime_status(runtime);
      const monitor::TickReport& r = m->tick(now_ns, out);
      if (!report_is_finite(r) || !m->vehicle().state().q.allFinite()) ++non_finite_ticks;
      ++ticks_at_level[static_cast<unsigned>(r.alert.level)];
      // status, wheels A/B, axle forces, criteria A/B (+ alert, health, limits, track quality in force)
      if (out.count < 6 || out.count > 10) ++bad_frame_counts;
      frames_out += static_cast<std::uint64_t>(out.count);
      for (int i = 0; i < out.count; ++i) {
        const std::uint32_t id = out.frame[static_cast<unsigned>(i)].id;
        if (id == static_cast<std::uint32_t>(can::MessageId::derailment_alert)) ++alert_frames;
        if (id == static_cast<std::uint32_t>(can::MessageId::monitor_health)) ++health_frames;
        if (id == static_cast<std::uint32_t>(can::MessageId::track_quality_in_force)) ++quality_frames;
        if (id == static_cast<std::uint32_t>(can::MessageId::derailment_limits)) {
          ++limits_frames;
          can::DerailmentLimits limits;
          if (!can::decode(out.frame[static_cast<unsigned>(i)], limits_receiver, limits).accepted()) ++rejected_limits;
          limits.counter = 0;
          if (last_limits_ns >= 0 && limits == last_limits && now_ns - last_limits_ns < 1'000'000'000)
            ++repeated_limits;
          last_limits = limits;
          last_limits_ns = now_ns;
        }
      }
      if ((k + 1) % kTicksPerMinute == 0)
        memory[static_cast<unsigned>((k + 1) / kTicksPerMinute)] = test::read_process_memory();
    }
#if DERAIL_SOAK_COUNTS_ALLOCATIONS
    allocations = guard.allocations();
#endif
  }
  const double run_s = seconds_since(run_t0);

  const monitor::MonitorCounters& c = m->counters();
  const test::SenderCounts& s = sender.counts();
  std::printf(
      "soak: %ld ticks (%.0f s simulated, %llu laps begun, of %.1f s each) in %.2f s wall (%.1f us/tick, real-time "
      "factor %.0f); "
      "start-up %.2f s\n",
      kTicks, static_cast<double>(kTicks) * 0.005, static_cast<unsigned long long>(s.laps_started),
      static_cast<double>(load.lap.duration_ns) * 1e-9, run_s, run_s / static_cast<double>(kTicks) * 1e6,
      static_cast<double>(kTicks) * 0.005 / run_s, startup_s);
  std::printf(
      "soak: frames in %llu (rejected %llu: %llu CRC, %llu counter skips, %llu unknown ids), out %llu "
      "(%llu alerts, %llu health); ticks normal/caution/warning/critical %llu/%llu/%llu/%llu; allocations %zu\n",
      static_cast<unsigned long long>(c.inputs_received), static_cast<unsigned long long>(c.inputs_rejected),
      static_cast<unsigned long long>(s.corrupted), static_cast<unsigned long long>(s.counter_skips),
      static_cast<unsigned long long>(s.unknown_ids), static_cast<unsigned long long>(c.frames_sent),
      static_cast<unsigned long long>(c.alerts_sent), static_cast<unsigned long long>(health_frames),
      static_cast<unsigned long long>(ticks_at_level[0]), static_cast<unsigned long long>(ticks_at_level[1]),
      static_cast<unsigned long long>(ticks_at_level[2]), static_cast<unsigned long long>(ticks_at_level[3]),
      allocations);
  for (unsigned i = 0; i < memory.size(); ++i)
    std::printf("soak: memory %s %u: VmRSS %lld kB, RssAnon %lld kB, VmHWM %lld kB\n",
                i == 0 ? "after start-up," : "minute", i, static_cast<long long>(memory[i].vm_rss_kB),
                static_cast<long long>(memory[i].rss_anon_kB), static_cast<long long>(memory[i].vm_hwm_kB));
  RecordProperty("run_s", std::to_string(run_s));
  RecordProperty("vm_rss_end_kB", std::to_string(memory[kMinutes].vm_rss_kB));

#if DERAIL_SOAK_COUNTS_ALLOCATIONS
  EXPECT_EQ(allocations, 0u) << "heap allocations in " << kMinutes << " minutes of ticks after start-up";
#endif
  for (const test::ProcessMemory& p : memory) ASSERT_TRUE(p.ok) << "could not read /proc/self/status";
  EXPECT_LE(memory[kMinutes].rss_anon_kB - memory[1].rss_anon_kB, kRssAnonGrowthTolerance_kB)
      << "anonymous resident memory grew from minute 1 (" << memory[1].rss_anon_kB << " kB) to minute " << kMinutes
      << " (" << memory[kMinutes].rss_anon_kB << " kB)";
  EXPECT_LE(memory[kMinutes].vm_rss_kB - memory[1].vm_rss_kB, kVmRssGrowthTolerance_kB)
      << "resident memory grew from minute 1 (" << memory[1].vm_rss_kB << " kB) to minute " << kMinutes << " ("
      << memory[kMinutes].vm_rss_kB << " kB)";

  // Counters: exact, from what was sent and what came out.
  EXPECT_EQ(c.ticks, static_cast<std::uint64_t>(kTicks)) << "120 000 for 10 minutes";
  EXPECT_EQ(c.inputs_received, s.frames_sent);
  EXPECT_EQ(c.inputs_rejected, s.expected_rejects());
  EXPECT_EQ(m->decoder().unknown_id_count(), s.unknown_ids);
  EXPECT_EQ(m->decoder().motion_receiver().reject_count(can::RejectReason::counter_skipped), s.counter_skips);
  EXPECT_EQ(c.frames_sent, frames_out);
  EXPECT_EQ(bad_frame_counts, 0u) << "ticks with other than 6..10 output frames";
  EXPECT_EQ(c.alerts_sent, alert_frames);
  EXPECT_EQ(health_frames, static_cast<std::uint64_t>(kTicks / 200)) << "MonitorHealth is 1 Hz";
  // DerailmentLimits: every second and whenever a limit changes (the FRA and Weinstock Nadal
  // limits follow the live contact angle of a wheel on its flange), so at least 1 Hz and at most
  // once a tick.
  EXPECT_GE(limits_frames, static_cast<std::uint64_t>(kTicks / 200)) << "DerailmentLimits at least 1 Hz";
  EXPECT_LE(limits_frames, static_cast<std::uint64_t>(kTicks)) << "DerailmentLimits at most once a tick";
  EXPECT_EQ(rejected_limits, 0u) << "DerailmentLimits frames the codec rejects";
  EXPECT_EQ(repeated_limits, 0u) << "DerailmentLimits sent again within the second with the same signals";
  EXPECT_GT(limits_frames, static_cast<std::uint64_t>(kTicks / 200))
      << "the flanging wheels' limits should change on this route";
  // The route sends no TrackQuality: the configured class all along, its frame at 1 Hz.
  EXPECT_EQ(quality_frames, static_cast<std::uint64_t>(kTicks / 200))
      << "TrackQualityInForce is 1 Hz while the class holds";
  EXPECT_EQ(c.frames_sent, 6 * c.ticks + c.alerts_sent + health_frames + limits_frames + quality_frames);
  EXPECT_EQ(c.model_resets, 0u);
  EXPECT_EQ(non_finite_ticks, 0u) << "ticks with a non-finite output or state";
  // The route is what it claims to be: several laps, every fault, every level reached.
  const std::uint64_t whole_laps = static_cast<std::uint64_t>(kTicks * kTick_ns / load.lap.duration_ns);
  EXPECT_GE(whole_laps, kMinutes >= 10 ? 4u : 1u);
  EXPECT_GE(s.laps_started, whole_laps);
  EXPECT_GE(s.corrupted, whole_laps * 15u);
  EXPECT_GE(s.counter_skips, whole_laps);
  EXPECT_GE(s.unknown_ids, whole_laps);
  for (unsigned level = 0; level < ticks_at_level.size(); ++level)
    EXPECT_GT(ticks_at_level[level], 0u) << "no tick at alert level " << level;
}

#if DERAIL_SOAK_COUNTS_ALLOCATIONS
// The soak's "no allocation" means something only if the guard sees allocations in this binary.
void* volatile g_soak_escape = nullptr;  // the pointer escapes: the new/delete pair cannot be elided
TEST(MonitorSoak, AllocationGuardCountsAnAllocation) {
  test::AllocGuard guard;
  auto v = std::make_unique<std::array<double, 64>>();
  g_soak_escape = v.get();
  EXPECT_GE(guard.allocations(), 1u);
}
#endif

// The sizes of what the monitor keeps (printed for the performance table; bounded so that a replay can keep a
// Monitor on the stack of the main thread, as `derail replay` does).
TEST(MonitorMemory, SizesOfModelStateWorkspaceAndMonitor) {
  const std::size_t state_B = sizeof(model::VehicleState);
  const std::size_t workspace_B = sizeof(model::Rk4Workspace<model::kStates>);
  const std::size_t vehicle_B = sizeof(model::Vehicle);
  const std::size_t monitor_B = sizeof(monitor::CanMonitor);
  const std::size_t map_B = sizeof(monitor::CurvingMap);
  std::printf(
      "sizes: VehicleState %zu B, Rk4Workspace %zu B, model::Vehicle %zu B, monitor::CanMonitor %zu B, "
      "CurvingMap %zu B (fixed capacity: its cells inline)\n",
      state_B, workspace_B, vehicle_B, monitor_B, map_B);
  RecordProperty("monitor_B", std::to_string(monitor_B));
  EXPECT_EQ(state_B, static_cast<std::size_t>(model::kStates) * sizeof(double)) << "the state is the 62 doubles";
  EXPECT_EQ(workspace_B, 5 * state_B) << "k1..k4 and the stage";
  // The Cortex-M7 image keeps one in its 256 KiB of RAM beside the frame buffers and a 32 KiB
  // stack: the binned windows of the criteria and of the Y/Q processing hold 128 entries each.
  EXPECT_LT(monitor_B, std::size_t{128} * 1024) << "a CanMonitor must fit the microcontroller's RAM with room to spare";
}
