#pragma once
// The model against published references (docs/validation.md): each case reads its reference
// values from a data file in tests/validation/data (which says where the numbers come from), runs
// the model's own code on the same set-up and compares, quantity by quantity, with a stated
// tolerance and the physical reason for it. The tests (tests/validation) and the report
// (derail-validation-report, scripts/validation-report.sh) call the same functions.
#include <string>
#include <utility>
#include <vector>

namespace derail::validation {

struct Comparison {
  std::string quantity;   // what is compared, e.g. "contact angle, right wheel"
  std::string condition;  // where, e.g. "shift 6.5 mm"
  std::string unit;
  double reference = 0.0;
  double value = 0.0;
  double tolerance = 0.0;  // on |value - reference|, in `unit`
  bool pass = false;
};

// A group of comparisons with one tolerance and one reason.
struct ComparisonGroup {
  std::string quantity;
  std::string tolerance_text;  // "1.0 deg", "15 % of the reference"
  std::string reason;          // the physical reason for the tolerance
  std::vector<Comparison> rows;
  // Where the model disagrees beyond the defensible tolerance for a known, documented reason
  // (docs/physics.md, section 13): the reason, and the bound on the worst difference that the
  // measured disagreement must stay within (so that it cannot grow unnoticed). Empty: none.
  std::string known_limitation;
  double limitation_bound = 0.0;
  // Shown for information only (e.g. a law outside its range); never a test.
  bool informative = false;
  bool pass() const;                // every row within its tolerance
  bool acceptable() const;          // pass, or a known limitation within its bound
  std::string status() const;       // "pass", "known limitation", "fail", "informative"
  double worst_difference() const;  // largest |value - reference| (in the rows' unit)
};

struct Curve {
  std::string title;
  std::vector<std::pair<double, double>> points;
};
struct Figure {
  std::string name;  // file stem, e.g. "mbench_contact_angle"
  std::string title, x_label, y_label;
  std::vector<Curve> curves;
  bool points_for_first = true;  // the first curve (the reference) as points, the others as lines
};

struct CaseResult {
  std::string id;  // "mbench_a22"
  std::string title;
  std::string source;  // the reference's citation (title, repository and path)
  std::string setup;   // how the model was run
  std::string error;   // non-empty: the case could not run (a data file, the set-up); it fails
  std::vector<ComparisonGroup> groups;
  std::vector<Figure> figures;
  std::vector<std::string> notes;  // findings, limitations (measured)
  bool pass() const;
};

// `data_dir`: tests/validation/data.
CaseResult mbench_a22_case(const std::string& data_dir);
CaseResult kalker_coefficients_case(const std::string& data_dir);
CaseResult creep_curve_case(const std::string& data_dir);
CaseResult nadal_flange_climb_case();
CaseResult en15302_conicity_case(const std::string& data_dir);
CaseResult dytsi_contact_geometry_case(const std::string& data_dir);
std::vector<CaseResult> all_cases(const std::string& data_dir);

// EN 15302's tolerance on the equivalent conicity of its reference cases: +- min(0.05, 0.5 x the
// reference conicity), and 0.01 where the reference is below 0.02 (a band of zero width cannot be
// met by any calculation; the reference band in the source's files is +0.010 at zero conicity).
double en15302_conicity_tolerance(double reference_conicity);

// The report: Markdown, figures referenced as `figure_dir_in_md`/NAME.svg.
std::string report_markdown(const std::vector<CaseResult>& cases, const std::string& figure_dir_in_md);

// Draws every figure of `cases` into `figure_dir` as NAME.svg (gnuplot). "" or the error.
std::string write_figures(const std::vector<CaseResult>& cases, const std::string& figure_dir);

}  // namespace derail::validation
