#include "derail/cli/cli_checks.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <system_error>

namespace derail::cli {
namespace {

// The option's text as a double, as CLI11 itself converts it; false if it is not a number.
bool to_double(const std::string& text, double& v) { return CLI::detail::lexical_cast(text, v); }

}  // namespace

void usage_error(int& exit_status, std::string_view command, std::string_view message) {
  fmt::print(stderr, "derail {}: {}\n", command, message);
  exit_status = 2;
}

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0.0;
        if (!to_double(text, v)) return fmt::format("'{}' is not a number", text);
        if (!std::isfinite(v) || v < lo || v > hi) return fmt::format("{} is outside {:g} ... {:g}", text, lo, hi);
        return "";
      },
      fmt::format("FINITE in [{:g}, {:g}]", lo, hi));
}

CLI::Validator finite_positive(double hi) {
  return CLI::Validator(
      [hi](std::string& text) -> std::string {
        double v = 0.0;
        if (!to_double(text, v)) return fmt::format("'{}' is not a number", text);
        if (!std::isfinite(v) || !(v > 0.0) || v > hi)
          return fmt::format("{} is not finite, > 0 and at most {:g}", text, hi);
        return "";
      },
      fmt::format("FINITE in (0, {:g}]", hi));
}

CLI::Validator thread_count() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long n = 0;
        if (!CLI::detail::lexical_cast(text, n) || n < 0 || n > kMaxThreads)
          return fmt::format("'{}' is not a worker count 0 ... {} (0: all cores)", text, kMaxThreads);
        return "";
      },
      fmt::format("INT in [0, {}]", kMaxThreads));
}

std::string contradicting_variants(const std::vector<std::string>& variants) {
  std::map<std::string, std::string> seen;  // NAME -> the first --set that gave it
  for (const std::string& v : variants) {
    const std::string name = v.substr(0, v.find('='));
    const auto [it, inserted] = seen.try_emplace(name, v);
    if (!inserted && it->second != v)
      return fmt::format("--set {} and --set {} contradict each other: give {} once", it->second, v, name);
  }
  return "";
}

int run_command_line(CLI::App& app, int argc, char** argv, const int& exit_status, const char* program) {
  int status = 0;
  try {
    app.parse(argc, argv);
    status = exit_status;
  } catch (const CLI::ParseError& e) {
    // app.exit prints the message (naming the option) or the help (to std::cout); its codes are
    // CLI11's own.
    if (app.exit(e) != 0) return 2;
    if (!std::cout.flush()) {
      std::fprintf(stderr, "%s: cannot write to standard output: %s\n", program, std::strerror(errno));
      return 1;
    }
    return 0;
  } catch (const std::system_error& e) {
    // fmt::print throws when a write fails (standard output closed, a full disk).
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
  // What a command printed directly: flushed and checked here, not at exit, where a failure
  // would pass unseen.
  const bool flushed = std::fflush(stdout) == 0;
  const int flush_errno = errno;
  if ((!flushed || std::ferror(stdout) != 0) && status == 0) {
    std::fprintf(stderr, "%s: cannot write to standard output: %s\n", program,
                 flushed ? "an earlier write failed" : std::strerror(flush_errno));
    return 1;
  }
  return status;
}

}  // namespace derail::cli
