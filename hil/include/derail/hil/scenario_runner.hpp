#pragma once
// `derail-hil run`: one scenario end to end. The input log is the committed recording
// <dir>/NAME.in.log next to NAME.toml when present (the recording is the source of truth), else
// generated from the TOML (--regenerate rewrites the recording). Offline: `derail replay` runs as a
// child process over it (frames inside an interface-down window removed) and its output is
// compared byte for byte with the golden <dir>/NAME.out.log (--update-golden rewrites it,
// atomically). Live: part B's run_live() plays it onto the bus against `derail monitor`. Either
// way the outputs are evaluated against the expectations; one line per expectation is printed.
#include <cstdio>
#include <string>

#include "derail/hil/expectations.hpp"
#include "derail/hil/scenario.hpp"

namespace derail::hil {

struct RunOptions {
  bool offline = false;
  std::string derail_exe;               // the `derail` executable
  std::string iface = "vcan0";          // live
  std::string keep_dir;                 // keep inputs, outputs and configs here; "" a temp dir, removed
  bool update_golden = false;           // offline: rewrite NAME.out.log
  bool compare_golden = true;           // offline: compare with NAME.out.log
  bool regenerate = false;              // rewrite NAME.in.log from the TOML first
  std::string monitor_config_override;  // replaces the scenario's monitor configuration
  std::string dds_config;               // live DDS scenarios: the input feeder's Cyclone XML ("" loopback)
  std::string dds_naming;               // live DDS scenarios: "native" or "ros2", the feeder's and the monitor's
  // A two-channel pair (docs/safety.md): the monitor as channel a, a second one as channel b
  // (pair_exe, "" the same derail), their records compared (pair_records.hpp). Offline: a replays
  // the input, b the input with a's frames, a again with b's records heard. The scenario's
  // expectations and golden see the master's outputs without its records.
  bool pair = false;
  std::string pair_exe;
  int pair_max_missing_ticks = 0;  // > 0: the pair's [pair] max_missing_ticks (0: the configuration's)
};

struct ScenarioRun {
  bool ran = false;  // false: the run itself failed (error says why)
  std::string error;
  Evaluation evaluation;
  bool golden_matches = true;
  std::string golden;  // what the golden comparison said ("" offline without comparison, or live)
  double wall_s = 0.0;
  std::string input_origin;                  // "recording PATH", ...
  std::vector<candump::LoggedFrame> input;   // what went on the bus (or into the replay)
  std::vector<candump::LoggedFrame> output;  // what the monitor answered, in the input's time base
  bool passed() const { return ran && golden_matches && evaluation.passed(); }
};

// The input log a run uses: the recording if present (and not regenerating), else generated.
struct ScenarioInput {
  bool ok = false;
  std::string error;
  std::vector<candump::LoggedFrame> frames;
  std::string origin;  // "recording PATH" or "generated from PATH"
};
ScenarioInput scenario_input(const Scenario& scenario, bool regenerate);

// <dir of the TOML>/NAME.in.log and NAME.out.log.
std::string recording_path(const Scenario& scenario);
std::string golden_path(const Scenario& scenario);

ScenarioRun run_scenario(const Scenario& scenario, const RunOptions& options, std::FILE* out);

// Offline pair: the checker's run on the master's bus (with the scenario's [pair] fault on its
// side), then the master's run hearing the checker, whose outputs (without records) are the run's.
// Verdicts: with no fault, the records agree and the master's outputs stay what they were without
// the checker; with one, the pair fails after it (its timing is the scenario's [[expect.level]]).
struct PairOfflineRun {
  std::string error;  // "" when it ran
  std::vector<Verdict> verdicts;
  std::vector<candump::LoggedFrame> master_outputs;
};
PairOfflineRun run_pair_offline(const Scenario& scenario, const std::vector<candump::LoggedFrame>& input,
                                const std::vector<candump::LoggedFrame>& master_bus, const std::string& config,
                                const RunOptions& options, const std::string& work_prefix);

// Prints the verdict lines and latency line of an evaluation.
void print_evaluation(const Evaluation& evaluation, std::FILE* out);

}  // namespace derail::hil
