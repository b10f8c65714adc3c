// The JUnit XML of derail-hil (--junit): counts per suite and in all, one case per expectation
// named as the report names it, the failure saying what was expected and seen, the golden
// comparison and a run that could not be carried out as cases, and text that cannot break the XML.
#include "derail/hil/junit_report.hpp"

#include <gtest/gtest.h>

using namespace derail::hil;

namespace {
bool has(const std::string& xml, const std::string& part) { return xml.find(part) != std::string::npos; }
}  // namespace

TEST(JunitReport, OneSuitePerScenarioOneCasePerExpectationWithCounts) {
  Scenario a, b;
  a.name = "first_one";
  a.source_path = "hil/scenarios/first_one.toml";
  b.name = "second_one";
  ScenarioRun ra, rb;
  ra.ran = rb.ran = true;
  ra.wall_s = 1.25;
  rb.wall_s = 0.5;
  ra.golden = "byte for byte: identical";
  rb.golden = "differs at byte 7";
  rb.golden_matches = false;
  ra.evaluation.verdicts = {{"outputs", VerdictResult::pass, "frames", "3 frames"},
                            {"only offline", VerdictResult::skipped, "offline only", "live run"}};
  rb.evaluation.verdicts = {{"level", VerdictResult::fail, "first warning in [1, 2] s", "never reached"}};
  const std::string xml = junit_report_xml({a, b}, {ra, rb}, true);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites ", 0), 0U) << xml;
  EXPECT_TRUE(has(xml, R"x(tests="5" failures="2" errors="0" skipped="1" time="1.750">)x")) << xml;
  EXPECT_TRUE(has(
      xml,
      R"x(<testsuite name="first_one" tests="3" failures="0" errors="0" skipped="1" time="1.250" file="hil/scenarios/first_one.toml">)x"))
      << xml;
  EXPECT_TRUE(has(xml, R"x(<testcase name="outputs" classname="first_one" time="0.000"/>)x")) << xml;
  EXPECT_TRUE(has(xml, R"x(<skipped message="offline only (live run)"/>)x")) << xml;
  EXPECT_TRUE(has(xml, R"x(<testsuite name="second_one" tests="2" failures="2" errors="0")x")) << xml;
  EXPECT_TRUE(has(xml, R"x(<failure message="expected first warning in [1, 2] s; seen never reached")x")) << xml;
  EXPECT_TRUE(has(xml, R"x(<testcase name="golden output" classname="second_one" time="0.000">)x")) << xml;
  EXPECT_TRUE(has(xml, R"x(<failure message="differs at byte 7")x")) << xml;
}

TEST(JunitReport, LiveHasNoGoldenCaseAndAFailedRunIsAnError) {
  Scenario a;
  a.name = "broken";
  ScenarioRun r;
  r.ran = false;
  r.error = "cannot start derail";
  r.golden = "not compared";
  const std::string xml = junit_report_xml({a}, {r}, false);
  EXPECT_TRUE(has(xml, R"x(<testsuites name="derail-hil (live)" tests="1" failures="0" errors="1")x")) << xml;
  EXPECT_TRUE(has(xml, R"x(<error message="cannot start derail" type="run">)x")) << xml;
  EXPECT_FALSE(has(xml, "golden output")) << xml;
}

TEST(JunitReport, MarkupQuotesLineBreaksAndControlCharactersAreEscaped) {
  Scenario a;
  a.name = "s<&>";
  ScenarioRun r;
  r.ran = true;
  r.evaluation.verdicts = {{"a \"b\" 'c'", VerdictResult::fail, "x\ny", std::string("z\x01")}};
  const std::string xml = junit_report_xml({a}, {r}, true);
  EXPECT_TRUE(has(xml, R"x(<testsuite name="s&lt;&amp;&gt;")x")) << xml;
  EXPECT_TRUE(has(xml, R"x(<testcase name="a &quot;b&quot; &apos;c&apos;" classname="s&lt;&amp;&gt;")x")) << xml;
  EXPECT_TRUE(has(xml, R"x(message="expected x&#10;y; seen z?")x")) << xml;
}

TEST(JunitReport, AnUnwritableFileIsAnErrorNamingIt) {
  const std::string e = write_junit_report("/nonexistent-dir/x.xml", {}, {}, true);
  EXPECT_NE(e.find("/nonexistent-dir/x.xml"), std::string::npos) << e;
}
