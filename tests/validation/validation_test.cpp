// The model against published references, one test per case and comparison group; each group's
// tolerance and its physical reason are in validation_cases.cpp and in docs/validation.md. A group
// passes when every comparison is within its tolerance, or, for a documented limitation of the
// model (docs/physics.md, section 13), when its worst difference stays within the measured bound.
#include <gtest/gtest.h>

#include <cstdlib>

#include "validation_cases.hpp"

namespace {

std::string data_dir() {
  const char* d = std::getenv("DERAIL_VALIDATION_DATA");
  return d != nullptr ? d : "tests/validation/data";
}

void expect_case(const derail::validation::CaseResult& c) {
  ASSERT_TRUE(c.error.empty()) << c.error;
  ASSERT_FALSE(c.groups.empty());
  for (const auto& g : c.groups) {
    if (g.informative) continue;
    EXPECT_FALSE(g.rows.empty()) << g.quantity;
    std::string beyond;
    for (const auto& r : g.rows)
      if (!r.pass)
        beyond += "\n  " + r.condition + " " + r.quantity + ": reference " + std::to_string(r.reference) + ", derail " +
                  std::to_string(r.value) + " " + r.unit;
    EXPECT_TRUE(g.acceptable()) << c.id << ": " << g.quantity << " (tolerance " << g.tolerance_text << "; worst "
                                << g.worst_difference() << ")" << beyond;
  }
}

}  // namespace

TEST(Validation, ManchesterBenchmarkA22ContactGeometryAndForcesWithinTheirTolerances) {
  expect_case(derail::validation::mbench_a22_case(data_dir()));
}

TEST(Validation, KalkerCoefficientsMatchHisTableWithinHalfAPercentAtItsColumnsAndOnePercentBetween) {
  expect_case(derail::validation::kalker_coefficients_case(data_dir()));
}

TEST(Validation, CreepCurveOfBothLawsAgainstKalkersExactTheoryWithinTheirTolerances) {
  expect_case(derail::validation::creep_curve_case(data_dir()));
}

TEST(Validation, FlangeClimbAtNadalsLimitWithinFivePercent) {
  expect_case(derail::validation::nadal_flange_climb_case());
}

// The data files are read with their errors named: a missing file names its path.
TEST(Validation, AMissingDataFileFailsTheCaseNamingThePath) {
  const derail::validation::CaseResult c = derail::validation::mbench_a22_case("/nonexistent-dir");
  EXPECT_NE(c.error.find("/nonexistent-dir/mbench_a22.csv"), std::string::npos) << c.error;
  EXPECT_FALSE(c.pass());
}
