#pragma once
// Checks a scenario's expectations against the monitor's output frames. Inputs and outputs are
// candump LoggedFrames in the input log's time base (offline: `derail replay --out`; live: the
// bus recorder); scenario time 0 is the first input frame. One Verdict per expectation, plus the
// input-to-alert latencies: for every level change of DerailmentStatus or DerailmentAlert, the
// time from the last input frame at or before it to the output frame that shows it (live: the
// bus and scheduling latency; offline: the 5 ms tick quantisation). Changes to "inputs lost" are
// left out: the time since the last input is then the stale limit, not a latency.
#include <cstddef>
#include <string>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/hil/output_timeline.hpp"
#include "derail/hil/scenario.hpp"

namespace derail::hil {

enum class VerdictResult : std::uint8_t { pass, fail, skipped };
std::string_view to_string(VerdictResult result);  // "PASS", "FAIL", "SKIP"

struct Verdict {
  std::string name;  // the expectation's name, e.g. "level[1] critical"
  VerdictResult result = VerdictResult::fail;
  std::string expected;  // "first critical in [18.000, 21.000] s"
  std::string seen;      // "first critical at 19.420 s"
};

struct LatencyStats {
  std::size_t count = 0;  // level changes measured
  double p50_ms = 0.0;
  double max_ms = 0.0;
};

struct Evaluation {
  std::vector<Verdict> verdicts;
  LatencyStats latency;
  OutputTimeline timeline;
  bool passed() const;  // no verdict failed
};

struct EvaluateOptions {
  bool live = false;  // use live bounds, skip offline_only expectations
};

Evaluation evaluate(const Scenario& scenario, const std::vector<candump::LoggedFrame>& input,
                    const std::vector<candump::LoggedFrame>& output, const EvaluateOptions& options = {});

}  // namespace derail::hil
