#pragma once
// The progress of a long command on standard error (`derail sweep`, `critical-speed`, `map build`,
// `report`, `derail-hil run`): done/total, the time elapsed and an estimate of the time left,
//   derail sweep: 12/40 (30 %), 0:14 elapsed, about 0:33 left
// Shown only when standard error is a terminal and the command was not given --quiet, so a log,
// a pipe or a CI job gets none of it. Rewritten in place (carriage return) at most four times a
// second, or as a line of its own per update (for a command whose own lines go to the same
// terminal meanwhile). Thread-safe: workers of parallel_for report into one reporter. A host
// tool: never in the monitor's libraries.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>

namespace derail::tools {

// The text for `done` of `total` after `elapsed_s`: the estimate is the mean time per unit so
// far times the units left ("estimating" before the first unit is done).
std::string progress_text(std::string_view label, long done, long total, double elapsed_s);

// "m:ss", or "h:mm:ss" from an hour on; negative or non-finite as "0:00".
std::string clock_text(double seconds);

// Whether progress is wanted on `err`: a terminal, and not quiet.
bool progress_wanted(std::FILE* err, bool quiet);

class ProgressReporter {
 public:
  enum class Style { in_place, lines };
  // `enabled` false: the reporter prints nothing (progress_wanted(err, quiet) decides it).
  ProgressReporter(std::FILE* err, std::string label, long total, bool enabled, Style style = Style::in_place);
  ~ProgressReporter();  // finish()
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  void step();             // one more unit done
  void update(long done);  // `done` units done (never goes back)
  void finish();           // the final count, and the line ended (if anything was shown)
  long done() const;

  static constexpr double kMinInterval_s = 0.25;  // in place: at most 4 updates a second

 private:
  void show_locked(bool force);

  std::FILE* err_;
  std::string label_;
  long total_;
  bool enabled_;
  Style style_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_shown_{};
  bool shown_ = false;
  bool finished_ = false;
  long done_ = 0;
  mutable std::mutex mutex_;
};

}  // namespace derail::tools
