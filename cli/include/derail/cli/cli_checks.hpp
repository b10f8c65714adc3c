#pragma once
// The command line's one set of checks, shared by `derail` (cli/), its tools' option files
// (tools/profiles) and `derail-hil` (hil/):
//  - validators for the numeric options (CLI11's own CLI::Range lets "nan" through): every
//    numeric option has a range that keeps the run's time and memory bounded, and an option out
//    of it is an error naming the option;
//  - run_command_line(), which every program's main() ends with: a CLI error (unknown option,
//    a value that does not convert, one out of range, a missing argument) exits 2 naming the
//    option, as README's conventions say (CLI11's own codes are 100 ... 115); --help exits 0; and
//    a failed write to standard output exits 1 ("cannot write to standard output").
// Output to standard output goes through files::write_output("-", ...) (io/files), which checks
// the write and the flush; run_command_line() checks the stream once more at the end, for what a
// command printed directly.
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace derail::cli {

// A finite number in [lo, hi].
CLI::Validator finite_in(double lo, double hi);
// A finite number in (0, hi]: durations, intervals, steps.
CLI::Validator finite_positive(double hi);

// --threads: 0 (all cores) up to this many workers.
inline constexpr int kMaxThreads = 256;
CLI::Validator thread_count();

// --set NAME=LEVEL given twice for one NAME with different levels ("Kpz=hard" and "Kpz=soft"):
// the message naming both, else "".
std::string contradicting_variants(const std::vector<std::string>& variants);

// A usage error a command's callback finds: "derail COMMAND: message" on standard error, and
// exit status 2.
void usage_error(int& exit_status, std::string_view command, std::string_view message);

// Parses argv on `app` (whose callbacks run the command and leave its status in exit_status) and
// returns the process's exit status: 2 for a CLI error, 0 for --help, 1 if standard output could
// not be written (when the command itself succeeded), else exit_status.
int run_command_line(CLI::App& app, int argc, char** argv, const int& exit_status, const char* program);

}  // namespace derail::cli
