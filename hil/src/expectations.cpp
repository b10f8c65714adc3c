#include "derail/hil/expectations.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace derail::hil {
namespace {

std::string window(double from_s, double to_s) { return fmt::format("[{:.3f}, {:.3f}] s", from_s, to_s); }

bool in_window(double t_s, double from_s, double to_s) { return t_s >= from_s && t_s <= to_s; }

Verdict make(const std::string& name, bool pass, std::string expected, std::string seen) {
  return {name, pass ? VerdictResult::pass : VerdictResult::fail, std::move(expected), std::move(seen)};
}

Verdict skipped(const std::string& name) { return {name, VerdictResult::skipped, "offline only", "live run"}; }

Verdict check_reached(const LevelReached& x, const OutputTimeline& tl) {
  const std::string_view level = monitor::to_string(x.level);
  std::string expected =
      fmt::format("first {} at or after {:.3f} s within [{:.3f}, {:.3f}] s", level, x.from_s, x.earliest_s, x.latest_s);
  if (x.reason) expected += fmt::format(", reason {}", monitor::to_string(*x.reason));
  const auto it = std::find_if(tl.status.begin(), tl.status.end(),
                               [&](const StatusSample& s) { return s.t_s >= x.from_s && s.message.level >= x.level; });
  if (it == tl.status.end()) {
    monitor::AlertLevel highest = monitor::AlertLevel::normal;
    for (const StatusSample& s : tl.status) {
      if (s.t_s >= x.from_s) highest = std::max(highest, s.message.level);
    }
    return make(x.name, false, expected,
                fmt::format("never reached (highest after {:.3f} s: {})", x.from_s, monitor::to_string(highest)));
  }
  const double t = it->t_s;
  std::string seen = fmt::format("first {} at {:.3f} s (DS_DqMax {:.4f})", monitor::to_string(it->message.level), t,
                                 it->message.dq_max);
  bool pass = t >= x.earliest_s && t <= x.latest_s;
  if (x.reason) {
    const auto a = std::find_if(tl.alerts.begin(), tl.alerts.end(),
                                [&](const AlertSample& s) { return s.t_s >= x.from_s && s.message.level >= x.level; });
    if (a == tl.alerts.end()) {
      seen += ", no DerailmentAlert at that level";
      pass = false;
    } else {
      seen += fmt::format(", alert at {:.3f} s reason {}", a->t_s, monitor::to_string(a->message.reason));
      pass = pass && a->message.reason == *x.reason;
    }
  }
  return make(x.name, pass, expected, seen);
}

// The reason of the latest DerailmentAlert sent up to (just after) a status sample: the monitor
// sends both in the same tick, the alert after the status.
std::optional<monitor::AlertReason> reason_at(const OutputTimeline& tl, double t_s) {
  const auto it = std::upper_bound(tl.alerts.begin(), tl.alerts.end(), t_s + 0.004,
                                   [](double t, const AlertSample& a) { return t < a.t_s; });
  if (it == tl.alerts.begin()) return std::nullopt;
  return (it - 1)->message.reason;
}

Verdict check_never_above(const LevelNeverAbove& x, const OutputTimeline& tl, bool live) {
  // Live, levels up to live_level are excused only when they come from stale inputs ("inputs
  // lost": a host stall), never from Y/Q, unloading or a prediction.
  const bool relaxed = live && x.live_level.has_value();
  std::string expected = fmt::format("level at most {} in {}", monitor::to_string(x.level), window(x.from_s, x.to_s));
  if (relaxed) expected += fmt::format(" (live: {} allowed for inputs lost)", monitor::to_string(*x.live_level));
  std::size_t n = 0, excused = 0;
  const StatusSample* worst = nullptr;
  for (const StatusSample& s : tl.status) {
    if (!in_window(s.t_s, x.from_s, x.to_s)) continue;
    ++n;
    if (s.message.level <= x.level) continue;
    if (relaxed && s.message.level <= *x.live_level && reason_at(tl, s.t_s) == monitor::AlertReason::inputs_lost) {
      ++excused;
      continue;
    }
    if (worst == nullptr || s.message.level > worst->message.level) worst = &s;
  }
  if (n == 0) return make(x.name, false, expected, "no DerailmentStatus frame in the window");
  if (worst == nullptr) {
    return make(x.name, true, expected,
                excused == 0 ? fmt::format("never above {} in {} frames", monitor::to_string(x.level), n)
                             : fmt::format("above {} only for inputs lost, in {} of {} frames",
                                           monitor::to_string(x.level), excused, n));
  }
  const auto reason = reason_at(tl, worst->t_s);
  return make(x.name, false, expected,
              fmt::format("{} at {:.3f} s (DS_DqMax {:.4f}, flags 0x{:03X}, alert reason {})",
                          monitor::to_string(worst->message.level), worst->t_s, worst->message.dq_max,
                          worst->message.flags, reason ? monitor::to_string(*reason) : std::string_view("none")));
}

Verdict check_dq(const DqRange& x, const OutputTimeline& tl) {
  std::string expected = fmt::format("peak DS_DqMax in {}", window(x.from_s, x.to_s));
  if (x.at_least) expected += fmt::format(" >= {:.4f}", *x.at_least);
  if (x.at_most) expected += fmt::format("{} <= {:.4f}", x.at_least ? " and" : "", *x.at_most);
  const StatusSample* peak = nullptr;
  for (const StatusSample& s : tl.status) {
    if (in_window(s.t_s, x.from_s, x.to_s) && (peak == nullptr || s.message.dq_max > peak->message.dq_max)) peak = &s;
  }
  if (peak == nullptr) return make(x.name, false, expected, "no DerailmentStatus frame in the window");
  const double v = peak->message.dq_max;
  const bool pass = (!x.at_least || v >= *x.at_least) && (!x.at_most || v <= *x.at_most);
  return make(x.name, pass, expected,
              fmt::format("peak {:.4f} at {:.3f} s (wheel {})", v, peak->t_s, peak->message.wheel));
}

Verdict check_flag(const FlagExpectation& x, const OutputTimeline& tl) {
  const std::string expected =
      fmt::format("{} {} in {}", x.flag, x.present ? "set at least once" : "never set", window(x.from_s, x.to_s));
  std::size_t n = 0, set = 0;
  double first = 0.0, last = 0.0;
  for (const StatusSample& s : tl.status) {
    if (!in_window(s.t_s, x.from_s, x.to_s)) continue;
    ++n;
    if ((s.message.flags & x.bit) != 0) {
      if (set == 0) first = s.t_s;
      last = s.t_s;
      ++set;
    }
  }
  if (n == 0) return make(x.name, false, expected, "no DerailmentStatus frame in the window");
  const std::string seen = set == 0 ? fmt::format("never set in {} frames", n)
                                    : fmt::format("set in {} of {} frames, {:.3f} to {:.3f} s", set, n, first, last);
  return make(x.name, x.present ? set > 0 : set == 0, expected, seen);
}

Verdict check_safe_speed(const SafeSpeedRange& x, const OutputTimeline& tl) {
  const std::string expected =
      fmt::format("DA_SafeSpeedKmh of 'Y/Q predicted ahead' alerts in {} within [{:.2f}, {:.2f}] km/h",
                  window(x.from_s, x.to_s), x.at_least_kmh, x.at_most_kmh);
  std::size_t n = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const AlertSample& a : tl.alerts) {
    if (!in_window(a.t_s, x.from_s, x.to_s) || a.message.reason != monitor::AlertReason::dq_predicted_ahead) continue;
    ++n;
    lo = std::min(lo, a.message.safe_speed_kmh);
    hi = std::max(hi, a.message.safe_speed_kmh);
  }
  if (n == 0) return make(x.name, false, expected, "no 'Y/Q predicted ahead' alert in the window");
  return make(x.name, lo >= x.at_least_kmh && hi <= x.at_most_kmh, expected,
              fmt::format("{} alerts, {:.2f} to {:.2f} km/h", n, lo, hi));
}

Verdict check_criterion(const CriterionExpectation& x, const OutputTimeline& tl) {
  const std::uint8_t bit = monitor::criterion_bit(x.criterion);
  const std::string_view label = monitor::label(x.criterion);
  std::string expected = fmt::format("{} {} in {}", label, x.present ? "exceeded at least once" : "never exceeded",
                                     window(x.from_s, x.to_s));
  if (x.present) expected += fmt::format(", first within [{:.3f}, {:.3f}] s", x.earliest_s, x.latest_s);
  if (x.first) expected += ", before any other criterion";
  if (x.dq_below) expected += fmt::format(", DS_DqMax below {:.3f} until then", *x.dq_below);
  std::size_t n = 0;
  const CriteriaSample* first = nullptr;
  for (const CriteriaSample& s : tl.criteria) {
    if (!in_window(s.t_s, x.from_s, x.to_s)) continue;
    ++n;
    if (first == nullptr && (s.message.exceeded & bit) != 0) first = &s;
  }
  if (n == 0) return make(x.name, false, expected, "no DerailmentCriteriaA frame in the window");
  if (!x.present) {
    return make(x.name, first == nullptr, expected,
                first == nullptr ? fmt::format("never exceeded in {} frames", n)
                                 : fmt::format("exceeded at {:.3f} s", first->t_s));
  }
  if (first == nullptr) return make(x.name, false, expected, fmt::format("never exceeded in {} frames", n));
  std::string seen = fmt::format("first exceeded at {:.3f} s", first->t_s);
  bool pass = first->t_s >= x.earliest_s && first->t_s <= x.latest_s;
  if (x.first) {
    std::uint8_t others = 0;
    for (const CriteriaSample& s : tl.criteria) {
      if (s.t_s < x.from_s || s.t_s > first->t_s) continue;
      others = static_cast<std::uint8_t>(others | (s.message.exceeded & ~bit));
    }
    if (others != 0) {
      std::string which;
      for (const monitor::Criterion c : monitor::kCriteria)
        if ((others & monitor::criterion_bit(c)) != 0)
          which += fmt::format("{}{}", which.empty() ? "" : ", ", monitor::label(c));
      seen += fmt::format("; before or with it: {}", which);
      pass = false;
    } else {
      seen += ", no other criterion before";
    }
  }
  if (x.dq_below) {
    double peak = 0.0;
    for (const StatusSample& s : tl.status)
      if (s.t_s >= x.from_s && s.t_s <= first->t_s) peak = std::max(peak, s.message.dq_max);
    seen += fmt::format(", DS_DqMax up to then {:.4f}", peak);
    pass = pass && peak < *x.dq_below;
  }
  return make(x.name, pass, expected, seen);
}

// What the loop did in a window: DerailmentStatus frames per second (one per tick; the window is
// half-open so that a steady 200 Hz gives exactly 200) and the growth of MonitorHealth's overrun
// counter between the first and the last health frame in the window, per second.
struct LoopPace {
  std::size_t status_frames = 0;
  double rate_hz = 0.0;
  std::size_t health_frames = 0;
  std::int64_t overruns = 0;  // last - first
  double overruns_per_s = 0.0;
};

LoopPace pace_in(const OutputTimeline& tl, double from_s, double to_s) {
  LoopPace p;
  p.status_frames = static_cast<std::size_t>(std::count_if(
      tl.status.begin(), tl.status.end(), [&](const StatusSample& s) { return s.t_s >= from_s && s.t_s < to_s; }));
  p.rate_hz = static_cast<double>(p.status_frames) / (to_s - from_s);
  const HealthSample* first = nullptr;
  const HealthSample* last = nullptr;
  for (const HealthSample& h : tl.health) {
    if (!in_window(h.t_s, from_s, to_s)) continue;
    ++p.health_frames;
    if (first == nullptr) first = &h;
    last = &h;
  }
  if (p.health_frames >= 2 && last->t_s > first->t_s) {
    p.overruns = static_cast<std::int64_t>(last->message.overruns) - static_cast<std::int64_t>(first->message.overruns);
    p.overruns_per_s = static_cast<double>(p.overruns) / (last->t_s - first->t_s);
  }
  return p;
}

std::string describe(const LoopPace& p, double from_s, double to_s) {
  return fmt::format("{}: {} DerailmentStatus = {:.2f} Hz, overruns +{} in {} MonitorHealth = {:.2f}/s",
                     window(from_s, to_s), p.status_frames, p.rate_hz, p.overruns, p.health_frames, p.overruns_per_s);
}

Verdict check_period(const PeriodKept& x, const OutputTimeline& tl, bool live) {
  const double rate_lo = x.offline_rate_hz * (1.0 - x.offline_rate_tolerance);
  const double rate_hi = x.offline_rate_hz * (1.0 + x.offline_rate_tolerance);
  std::string expected = fmt::format("in {}: rate >= {:.2f} Hz", window(x.from_s, x.to_s), x.min_rate_hz);
  if (!live) expected += fmt::format(" and in [{:.2f}, {:.2f}] Hz", rate_lo, rate_hi);
  expected += fmt::format(" and >= {:.2f} x the reference {}'s; overruns/s <= {:.2f} x the reference's + {:.2f}",
                          x.min_rate_ratio, window(x.reference_from_s, x.reference_to_s), x.max_overrun_ratio,
                          x.overrun_allowance_per_s);
  const LoopPace w = pace_in(tl, x.from_s, x.to_s);
  const LoopPace ref = pace_in(tl, x.reference_from_s, x.reference_to_s);
  std::string seen = fmt::format("{}; reference {}", describe(w, x.from_s, x.to_s),
                                 describe(ref, x.reference_from_s, x.reference_to_s));
  // Without two health frames in a window its overruns are unknown: not a pass.
  if (w.health_frames < 2 || ref.health_frames < 2)
    return make(x.name, false, expected, seen + "; fewer than 2 MonitorHealth frames");
  std::vector<std::string> broken;
  if (w.rate_hz < x.min_rate_hz) broken.emplace_back("rate below the floor");
  if (!live && (w.rate_hz < rate_lo || w.rate_hz > rate_hi)) broken.emplace_back("offline rate off");
  if (w.rate_hz < x.min_rate_ratio * ref.rate_hz) broken.emplace_back("rate dropped against the reference");
  if (w.overruns_per_s > x.max_overrun_ratio * ref.overruns_per_s + x.overrun_allowance_per_s) {
    broken.emplace_back("overruns grew against the reference");
  }
  if (!broken.empty()) seen += fmt::format(": {}", fmt::join(broken, ", "));
  return make(x.name, broken.empty(), expected, seen);
}

bool is_input(const candump::LoggedFrame& f) {
  if (f.kind != candump::FrameKind::data || f.extended || f.fd) return false;
  return f.id == static_cast<std::uint32_t>(can::MessageId::vehicle_motion) ||
         f.id == static_cast<std::uint32_t>(can::MessageId::track_geometry) ||
         f.id == static_cast<std::uint32_t>(can::MessageId::track_preview);
}

LatencyStats latencies(const std::vector<candump::LoggedFrame>& input, const OutputTimeline& tl) {
  std::vector<std::int64_t> in_ns;
  for (const candump::LoggedFrame& f : input) {
    if (is_input(f)) in_ns.push_back(f.time_ns);
  }
  std::sort(in_ns.begin(), in_ns.end());
  std::vector<double> ms;
  const auto add = [&](std::int64_t out_ns) {
    const auto it = std::upper_bound(in_ns.begin(), in_ns.end(), out_ns);
    if (it != in_ns.begin()) ms.push_back(static_cast<double>(out_ns - *(it - 1)) * 1e-6);
  };
  // A change to "inputs lost" is caused by the absence of inputs: the time since the last one is
  // the stale limit, not a latency, and is left out.
  monitor::AlertLevel last = monitor::AlertLevel::normal;
  for (const StatusSample& s : tl.status) {
    if (s.message.level != last && s.t_s >= 0.0 && reason_at(tl, s.t_s) != monitor::AlertReason::inputs_lost)
      add(s.time_ns);
    last = s.message.level;
  }
  last = monitor::AlertLevel::normal;
  for (const AlertSample& a : tl.alerts) {
    if (a.message.level != last && a.t_s >= 0.0 && a.message.reason != monitor::AlertReason::inputs_lost)
      add(a.time_ns);
    last = a.message.level;
  }
  LatencyStats st;
  st.count = ms.size();
  if (ms.empty()) return st;
  std::sort(ms.begin(), ms.end());
  st.p50_ms = ms[(ms.size() - 1) / 2];
  st.max_ms = ms.back();
  return st;
}

}  // namespace

std::string_view to_string(VerdictResult result) {
  // Indexed by the result's value.
  constexpr std::array<std::string_view, 3> kTexts{"PASS", "FAIL", "SKIP"};
  static_assert(kTexts.size() == static_cast<std::size_t>(VerdictResult::skipped) + 1, "a text for every result");
  const auto i = static_cast<std::size_t>(result);
  return i < kTexts.size() ? kTexts[i] : "?";
}

bool Evaluation::passed() const {
  return std::none_of(verdicts.begin(), verdicts.end(),
                      [](const Verdict& v) { return v.result == VerdictResult::fail; });
}

Evaluation evaluate(const Scenario& sc, const std::vector<candump::LoggedFrame>& input,
                    const std::vector<candump::LoggedFrame>& output, const EvaluateOptions& options) {
  Evaluation ev;
  if (input.empty()) {
    ev.verdicts.push_back(make("inputs", false, "an input log with frames", "no input frames"));
    return ev;
  }
  const std::int64_t origin_ns = input.front().time_ns;
  ev.timeline = decode_outputs(output, origin_ns);
  const OutputTimeline& tl = ev.timeline;
  // The monitor must have answered, with frames that pass their own E2E checks.
  ev.verdicts.push_back(
      make("outputs", !tl.status.empty() && tl.rejected_frames == 0,
           "DerailmentStatus frames; status, alert, health and criteria frames all passing E2E and range checks",
           fmt::format("{} DerailmentStatus, {} DerailmentAlert, {} MonitorHealth, {} rejected", tl.status.size(),
                       tl.alerts.size(), tl.health.size(), tl.rejected_frames)));
  const bool live = options.live;
  // Each kind's verdicts in order; offline_only expectations are skipped live.
  const auto add = [&](const auto& list, const auto& check) {
    for (const auto& x : list) ev.verdicts.push_back(live && x.offline_only ? skipped(x.name) : check(x));
  };
  add(sc.expect.level, [&](const LevelReached& x) { return check_reached(x, tl); });
  add(sc.expect.max_level, [&](const LevelNeverAbove& x) { return check_never_above(x, tl, live); });
  add(sc.expect.dq_max, [&](const DqRange& x) { return check_dq(x, tl); });
  add(sc.expect.flag, [&](const FlagExpectation& x) { return check_flag(x, tl); });
  add(sc.expect.safe_speed, [&](const SafeSpeedRange& x) { return check_safe_speed(x, tl); });
  add(sc.expect.period, [&](const PeriodKept& x) { return check_period(x, tl, live); });
  add(sc.expect.criterion, [&](const CriterionExpectation& x) { return check_criterion(x, tl); });
  ev.latency = latencies(input, tl);
  return ev;
}

}  // namespace derail::hil
