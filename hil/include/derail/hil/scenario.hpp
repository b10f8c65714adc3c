#pragma once
// A HIL scenario as plain values: what the train sends (route, speed, rates, faults) and
// what the monitor must answer (expectations). Parsed from TOML by scenario_toml.hpp; turned into
// input frames by input_generator.hpp; checked by expectations.hpp. Times are scenario seconds,
// 0 = the first input frame.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "derail/can/frame_set.hpp"
#include "derail/can/messages.hpp"
#include "derail/monitor/criterion.hpp"

namespace derail::hil {

inline constexpr double kForever_s = std::numeric_limits<double>::infinity();

enum class Transport : std::uint8_t { can, dds };

// The input messages a scenario sends at its rates: the frame set's cyclic inputs
// (can::kCyclicInputMessages, in that order).
inline constexpr int kInputMessageCount = static_cast<int>(can::kCyclicInputMessages.size());

struct InputRates {
  double vehicle_motion_hz = 100.0;
  double track_geometry_hz = 20.0;
  double track_preview_hz = 10.0;
};

// One piece of route. The transition between two segments spans the exit transition of the first
// and the entry transition of the second; curvature and cant ramp linearly through it.
struct RouteSegment {
  double length_m = 0.0;
  double radius_m = 0.0;  // 0 = straight
  bool left = true;       // left-hand curve: positive curvature
  double cant_mm = 0.0;
  double entry_transition_m = 0.0;
  double exit_transition_m = 0.0;
  double curvature_per_m() const { return radius_m == 0.0 ? 0.0 : (left ? 1.0 : -1.0) / radius_m; }
};

struct SpeedPoint {
  double at = 0.0;  // time in s or distance in m, see SpeedProfile::by_distance
  double speed_kmh = 0.0;
};

// Piecewise linear speed; constant before the first and after the last point.
struct SpeedProfile {
  bool by_distance = false;
  std::vector<SpeedPoint> points;
};

struct IrregularitySpec {
  std::string spectrum;  // "german-low" | "german-high"
  std::uint64_t seed = 1;
};

enum class FaultKind : std::uint8_t {
  drop,            // frames of the messages not delivered (the sender's counter runs on)
  crc,             // CRC corrupted; with rate_hz: extra corrupted frames at that rate instead
  freeze_counter,  // the alive counter stops (frames otherwise valid)
  jump_counter,    // the alive counter jumps by `jump` once, at start_s
  stale,           // the messages stop (sender silent, counter stops)
  out_of_range,    // a signal's raw value set to `raw` (default: the field's maximum)
  unknown_ids,     // frames with ids outside the frame set, at rate_hz
  bus_off,         // SocketCAN error frame CAN_ERR_BUSOFF at start_s
  error_passive,   // SocketCAN error frame CAN_ERR_CRTL, rx/tx error passive, at start_s
  restart,         // SocketCAN error frame CAN_ERR_RESTARTED at start_s
  iface_down,      // bus action: the interface goes down at start_s
  iface_up,        // bus action: the interface comes up at start_s
};

struct Fault {
  FaultKind kind = FaultKind::drop;
  std::vector<can::MessageId> messages;  // message faults (inputs only)
  double start_s = 0.0;
  double end_s = kForever_s;
  int every_n = 1;                  // drop: every n-th frame of the window
  double rate_hz = 0.0;             // crc (storm), unknown_ids
  int jump = 5;                     // jump_counter
  std::string signal;               // out_of_range: DBC signal name
  std::optional<std::int64_t> raw;  // out_of_range raw value
  std::vector<std::uint32_t> ids;   // unknown_ids (default 0x300)
};

// What every expectation has: the name of its verdict line, and whether it is skipped live.
struct ExpectationBase {
  std::string name;
  bool offline_only = false;
};

// Most also have a window [from_s, to_s] (default: the whole run).
struct WindowedExpectation : ExpectationBase {
  double from_s = 0.0;
  double to_s = kForever_s;
};

// [[expect.level]]: the first time at or after from_s that DS_Level is at least `level` lies in
// [earliest_s, latest_s];
// with reason, the first DerailmentAlert at that level or above gives that reason.
struct LevelReached : ExpectationBase {
  double from_s = 0.0;  // the search starts here (already at the level here: reached here)
  monitor::AlertLevel level = monitor::AlertLevel::caution;
  double earliest_s = 0.0;
  double latest_s = kForever_s;
  std::optional<monitor::AlertReason> reason;
};

// [[expect.max_level]]: DS_Level never above `level` in [from_s, to_s].
struct LevelNeverAbove : WindowedExpectation {
  monitor::AlertLevel level = monitor::AlertLevel::normal;
  // Live bound when set: a scheduler stall of the loaded host can make the inputs stale for a
  // moment, which rightly raises caution ("inputs lost") for the hold time.
  std::optional<monitor::AlertLevel> live_level;
};

// [[expect.dq_max]]: the peak of DS_DqMax in [from_s, to_s] lies in [at_least, at_most].
struct DqRange : WindowedExpectation {
  std::optional<double> at_least;
  std::optional<double> at_most;
};

// [[expect.flag]]: a DS_Flags bit appears at least once (present) or never (!present) in the window.
struct FlagExpectation : WindowedExpectation {
  std::string flag;       // status flag name, e.g. "frames_rejected_last_second"
  std::uint16_t bit = 0;  // its mask
  bool present = true;
};

// [[expect.safe_speed]]: every DerailmentAlert with reason "Y/Q predicted ahead" in the window
// (at least one) recommends a DA_SafeSpeedKmh in [at_least_kmh, at_most_kmh].
struct SafeSpeedRange : WindowedExpectation {
  double at_least_kmh = 0.0;
  double at_most_kmh = 655.35;
};

// [[expect.period]]: the loop keeps its 5 ms period in [from_s, to_s] (e.g. under a frame storm),
// judged by the rate of DerailmentStatus frames (one per tick) and the growth of MonitorHealth's
// overrun counter (missed periods). Live, user-mode Linux on a loaded host misses ticks even when
// quiet, so the window is compared with a reference window of the same run; offline the replay
// ticks exactly, so the rate is checked against offline_rate_hz.
struct PeriodKept : WindowedExpectation {
  double reference_from_s = 0.0;
  double reference_to_s = 0.0;
  double min_rate_hz = 0.0;        // absolute floor, live and offline
  double min_rate_ratio = 0.9;     // rate >= ratio x the reference's rate
  double max_overrun_ratio = 1.5;  // overruns/s <= ratio x the reference's + allowance
  double overrun_allowance_per_s = 2.0;
  double offline_rate_hz = 200.0;         // offline: the rate exactly, within the tolerance
  double offline_rate_tolerance = 0.005;  // relative
};

// [[expect.criterion]]: a criterion's CA_Exceeded bit is set at least once (present) or never in
// the window; its first exceedance within [earliest_s, latest_s]; with `first`, no other criterion
// exceeded at or before it; with dq_below, DS_DqMax below that until it (it comes before any Y/Q
// limit).
struct CriterionExpectation : WindowedExpectation {
  monitor::Criterion criterion = monitor::Criterion::en14363_wheel_dq;
  bool present = true;
  double earliest_s = 0.0;
  double latest_s = kForever_s;
  bool first = false;
  std::optional<double> dq_below;
};

struct Expectations {
  std::vector<LevelReached> level;
  std::vector<LevelNeverAbove> max_level;
  std::vector<DqRange> dq_max;
  std::vector<FlagExpectation> flag;
  std::vector<SafeSpeedRange> safe_speed;
  std::vector<PeriodKept> period;
  std::vector<CriterionExpectation> criterion;
};

// [pair]: the scenario runs as a two-channel pair (derail-hil runs it so without --pair), and
// offline a fault is put on the checker's side of the bus: `checker_loses_input` (the first
// VehicleMotion frame at or after at_s never reaches it) or `checker_loses_records` (the master's
// records from at_s to to_s never do). Live runs have no fault (the bus is one for both).
enum class PairFault : std::uint8_t { none, checker_loses_input, checker_loses_records };
struct PairSpec {
  PairFault fault = PairFault::none;
  double at_s = 0.0;
  double to_s = kForever_s;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_path;  // the TOML file it came from
  double duration_s = 0.0;
  std::string monitor_config;  // absolute or relative to the working directory; "" none
  std::string monitor_inline;  // [monitor] table re-serialised as TOML; "" none
  InputRates rates;
  double jitter_ms = 0.0;
  std::uint64_t seed = 1;  // jitter
  Transport transport = Transport::can;
  std::string interface_name = "can0";  // as written in the generated log
  std::vector<RouteSegment> route;
  SpeedProfile speed;
  std::optional<IrregularitySpec> irregularity;
  std::vector<Fault> faults;
  std::optional<PairSpec> pair;
  Expectations expect;
};

std::string_view to_string(FaultKind kind);

}  // namespace derail::hil
