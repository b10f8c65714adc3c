#include "derail/hil/verdict_report.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace derail::hil {
namespace {

// A table cell: no '|' or line break may end it early.
std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += "<br>";
    else
      out += c;
  }
  return out;
}

std::size_t passed_count(const Evaluation& e) {
  return static_cast<std::size_t>(std::count_if(e.verdicts.begin(), e.verdicts.end(),
                                                [](const Verdict& v) { return v.result == VerdictResult::pass; }));
}

}  // namespace

std::string verdict_report_markdown(const std::vector<ReportEntry>& entries, bool offline, double wall_s) {
  const auto passed = static_cast<std::size_t>(
      std::count_if(entries.begin(), entries.end(), [](const ReportEntry& e) { return e.run->passed(); }));
  std::string md = fmt::format("# derail-hil run ({}): {} of {} scenarios passed\n\n", offline ? "offline" : "live",
                               passed, entries.size());
  md += fmt::format(
      "{:.1f} s in all. Each scenario below: its expectations, what was seen, and the picture of the run "
      "(Y/Q of every wheel, unloading, Sum Y per axle, speed and safe speed, curvature and cant, the alert "
      "level as bands).\n\n",
      wall_s);
  md += "| scenario | result | expectations held | golden output | plot |\n|---|---|---|---|---|\n";
  for (const ReportEntry& e : entries) {
    const Scenario& sc = *e.scenario;
    const ScenarioRun& r = *e.run;
    md += fmt::format("| [{0}](#{0}) | **{1}** | {2} of {3} | {4} | {5} |\n", sc.name, r.passed() ? "PASS" : "FAIL",
                      passed_count(r.evaluation), r.evaluation.verdicts.size(),
                      !offline           ? "live: not compared"
                      : r.golden.empty() ? "not compared"
                      : r.golden_matches ? "identical"
                                         : "differs",
                      e.plot.empty() ? "none" : fmt::format("[{}]({})", e.plot, e.plot));
  }
  for (const ReportEntry& e : entries) {
    const Scenario& sc = *e.scenario;
    const ScenarioRun& r = *e.run;
    md += fmt::format("\n## {}\n\n**{}**: {}\n\n", sc.name, r.passed() ? "PASS" : "FAIL", sc.description);
    md += fmt::format("- scenario: `{}`; input: {} frames, {}\n", sc.source_path, r.input.size(), r.input_origin);
    if (!r.golden.empty()) md += fmt::format("- golden output: {}\n", r.golden);
    if (!r.ran) md += fmt::format("- the run failed: {}\n", r.error);
    md += fmt::format("- latency input -> level change: {} changes, p50 {:.2f} ms, max {:.2f} ms\n",
                      r.evaluation.latency.count, r.evaluation.latency.p50_ms, r.evaluation.latency.max_ms);
    md += fmt::format("- wall time {:.1f} s\n\n", r.wall_s);
    if (!e.plot.empty())
      md += fmt::format("![{0}]({1})\n\n", sc.name, e.plot);
    else if (!e.plot_error.empty())
      md += fmt::format("No plot: {}\n\n", e.plot_error);
    md += "| result | expectation | expected | seen |\n|---|---|---|---|\n";
    for (const Verdict& v : r.evaluation.verdicts) {
      md += fmt::format("| {} | {} | {} | {} |\n",
                        v.result == VerdictResult::fail ? "**FAIL**" : std::string(to_string(v.result)), cell(v.name),
                        cell(v.expected), cell(v.seen));
    }
  }
  return md;
}

}  // namespace derail::hil
