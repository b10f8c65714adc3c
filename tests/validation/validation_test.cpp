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

TEST(Validation, En15302ConicityOfReferenceCasesE1ToE4WithinTheStandardsTolerance) {
  expect_case(derail::validation::en15302_conicity_case(data_dir()));
}

TEST(Validation, DytsiContactGeometryAnglesDeltaRAndKalkerCoefficientsWithinTheirTolerances) {
  expect_case(derail::validation::dytsi_contact_geometry_case(data_dir()));
}

// EN 15302's tolerance: min(0.05, half the conicity), and 0.01 for a conicity below 0.02 (its
// band at zero conicity), as in the reference files' columns 3 and 4.
TEST(Validation, En15302ToleranceIsHalfTheConicityUpToFiveHundredthsWithAHundredthAtZero) {
  EXPECT_DOUBLE_EQ(derail::validation::en15302_conicity_tolerance(0.0), 0.01);
  EXPECT_DOUBLE_EQ(derail::validation::en15302_conicity_tolerance(0.025), 0.0125);
  EXPECT_DOUBLE_EQ(derail::validation::en15302_conicity_tolerance(0.084), 0.042);
  EXPECT_DOUBLE_EQ(derail::validation::en15302_conicity_tolerance(0.303), 0.05);
}

// The data files are read with their errors named: a missing file names its path.
TEST(Validation, AMissingDataFileFailsTheCaseNamingThePath) {
  const derail::validation::CaseResult c = derail::validation::mbench_a22_case("/nonexistent-dir");
  EXPECT_NE(c.error.find("/nonexistent-dir/mbench_a22.csv"), std::string::npos) << c.error;
  EXPECT_FALSE(c.pass());
  const derail::validation::CaseResult e = derail::validation::en15302_conicity_case("/nonexistent-dir");
  EXPECT_NE(e.error.find("/nonexistent-dir/en15302_conicity.csv"), std::string::npos) << e.error;
  const derail::validation::CaseResult y = derail::validation::dytsi_contact_geometry_case("/nonexistent-dir");
  EXPECT_NE(y.error.find("/nonexistent-dir/dytsi_rsgeo_1o40.csv"), std::string::npos) << y.error;
}
