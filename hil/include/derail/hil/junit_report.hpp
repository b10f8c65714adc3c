#pragma once
// The verdicts of `derail-hil run` and `evaluate` as JUnit XML (`--junit FILE.xml`), the format
// CI servers read test results from: a <testsuites> root, one <testsuite> per scenario (time: the
// scenario's run time), one <testcase> per expectation named as the Markdown report and the
// printed lines name it (classname: the scenario). A failed expectation is a <failure> whose
// message says what was expected and what was seen; a skipped one <skipped>; offline, the golden
// comparison is a case of its own ("golden output"); a run that could not be carried out is an
// <error> case ("run"). A case's time is 0: every expectation is checked on the same recorded run
// at once, so only the scenario's time is measured.
#include <string>
#include <vector>

#include "derail/hil/scenario.hpp"
#include "derail/hil/scenario_runner.hpp"

namespace derail::hil {

// `scenarios[i]` ran as `runs[i]`; both the same length.
std::string junit_report_xml(const std::vector<Scenario>& scenarios, const std::vector<ScenarioRun>& runs,
                             bool offline);

// Writes it whole or not at all (files::write_file_atomically); "" on success, else a message
// naming the file and the reason.
std::string write_junit_report(const std::string& path, const std::vector<Scenario>& scenarios,
                               const std::vector<ScenarioRun>& runs, bool offline);

}  // namespace derail::hil
