#include "derail/hil/junit_report.hpp"

#include <fmt/format.h>

#include "derail/files/atomic_file.hpp"

namespace derail::hil {
namespace {

// Text for an attribute or element: the five markup characters escaped, line breaks kept as
// character references, and the control characters XML 1.0 forbids replaced by '?'.
std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      case '\t': out += "&#9;"; break;
      default: out += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
    }
  }
  return out;
}

enum class CaseKind { pass, failure, error, skipped };
struct Case {
  std::string name;
  CaseKind kind = CaseKind::pass;
  std::string message;
};

// The cases of one scenario, in the order the printed lines and the Markdown report give them.
std::vector<Case> cases_of(const ScenarioRun& r, bool offline) {
  std::vector<Case> cases;
  if (!r.ran) cases.push_back({"run", CaseKind::error, r.error});
  for (const Verdict& v : r.evaluation.verdicts) {
    switch (v.result) {
      case VerdictResult::pass: cases.push_back({v.name, CaseKind::pass, {}}); break;
      case VerdictResult::fail:
        cases.push_back({v.name, CaseKind::failure, fmt::format("expected {}; seen {}", v.expected, v.seen)});
        break;
      case VerdictResult::skipped:
        cases.push_back({v.name, CaseKind::skipped, fmt::format("{} ({})", v.expected, v.seen)});
        break;
    }
  }
  if (offline && !r.golden.empty())
    cases.push_back({"golden output", r.golden_matches ? CaseKind::pass : CaseKind::failure, r.golden});
  return cases;
}

std::size_t count(const std::vector<Case>& cases, CaseKind kind) {
  std::size_t n = 0;
  for (const Case& c : cases) n += c.kind == kind ? 1 : 0;
  return n;
}

std::string case_xml(const Case& c, const std::string& classname) {
  std::string x =
      fmt::format(R"(    <testcase name="{}" classname="{}" time="0.000")", xml_escape(c.name), xml_escape(classname));
  const std::string msg = xml_escape(c.message);
  switch (c.kind) {
    case CaseKind::pass: return x + "/>\n";
    case CaseKind::failure:
      return x + fmt::format(">\n      <failure message=\"{0}\" type=\"expectation\">{0}</failure>\n    </testcase>\n",
                             msg);
    case CaseKind::error:
      return x + fmt::format(">\n      <error message=\"{0}\" type=\"run\">{0}</error>\n    </testcase>\n", msg);
    case CaseKind::skipped: return x + fmt::format(">\n      <skipped message=\"{}\"/>\n    </testcase>\n", msg);
  }
  return x + "/>\n";
}

}  // namespace

std::string junit_report_xml(const std::vector<Scenario>& scenarios, const std::vector<ScenarioRun>& runs,
                             bool offline) {
  std::string suites;
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double time_s = 0.0;
  for (std::size_t i = 0; i < scenarios.size() && i < runs.size(); ++i) {
    const Scenario& sc = scenarios[i];
    const ScenarioRun& r = runs[i];
    const std::vector<Case> cases = cases_of(r, offline);
    const std::size_t f = count(cases, CaseKind::failure), e = count(cases, CaseKind::error),
                      s = count(cases, CaseKind::skipped);
    tests += cases.size();
    failures += f;
    errors += e;
    skipped += s;
    time_s += r.wall_s;
    suites += fmt::format(
        R"(  <testsuite name="{}" tests="{}" failures="{}" errors="{}" skipped="{}" time="{:.3f}" file="{}">)"
        "\n",
        xml_escape(sc.name), cases.size(), f, e, s, r.wall_s, xml_escape(sc.source_path));
    for (const Case& c : cases) suites += case_xml(c, sc.name);
    suites += "  </testsuite>\n";
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      R"x(<testsuites name="derail-hil ({})" tests="{}" failures="{}" errors="{}" skipped="{}" time="{:.3f}">)x"
      "\n{}</testsuites>\n",
      offline ? "offline" : "live", tests, failures, errors, skipped, time_s, suites);
}

std::string write_junit_report(const std::string& path, const std::vector<Scenario>& scenarios,
                               const std::vector<ScenarioRun>& runs, bool offline) {
  return files::write_file_atomically(path, junit_report_xml(scenarios, runs, offline));
}

}  // namespace derail::hil
