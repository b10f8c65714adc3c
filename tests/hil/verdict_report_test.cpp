// The verdict report (derail-hil run --report): one Markdown page with a row per scenario, each
// scenario's picture and every expectation with its verdict; table cells cannot be broken by the
// text they carry.
#include "derail/hil/verdict_report.hpp"

#include <gtest/gtest.h>

using namespace derail::hil;

TEST(VerdictReport, OneRowPerScenarioItsPictureAndEveryVerdict) {
  Scenario a, b;
  a.name = "first_one";
  a.description = "passes";
  a.source_path = "hil/scenarios/first_one.toml";
  b.name = "second_one";
  b.description = "fails";
  ScenarioRun ra, rb;
  ra.ran = rb.ran = true;
  ra.golden = "byte for byte: identical";
  ra.evaluation.verdicts = {{"outputs", VerdictResult::pass, "frames", "3 frames"},
                            {"a | b", VerdictResult::pass, "x\ny", "seen"}};
  rb.evaluation.verdicts = {{"level", VerdictResult::fail, "warning", "never reached"}};
  const std::string md =
      verdict_report_markdown({{&a, &ra, "first_one.png", ""}, {&b, &rb, "", "gnuplot missing"}}, true, 1.5);
  EXPECT_EQ(md.rfind("# derail-hil run (offline): 1 of 2 scenarios passed", 0), 0U) << md;
  EXPECT_NE(md.find("| [first_one](#first_one) | **PASS** | 2 of 2 | identical | [first_one.png](first_one.png) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| [second_one](#second_one) | **FAIL** | 0 of 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("![first_one](first_one.png)"), std::string::npos);
  EXPECT_NE(md.find("No plot: gnuplot missing"), std::string::npos);
  EXPECT_NE(md.find("| **FAIL** | level | warning | never reached |"), std::string::npos) << md;
  EXPECT_NE(md.find("| PASS | a \\| b | x<br>y | seen |"), std::string::npos) << md;
}
