#pragma once
// Kalker's linear creep coefficients C11, C22, C23, C33 over his table: 19 axis ratios (a/b =
// 0.1 ... 1 in steps of 0.1, then b/a = 0.9 ... 0.1), three Poisson ratios (0, 0.25, 0.5)
// (Kalker, "On the rolling contact of two elastic bodies in the presence of dry friction",
// thesis, Delft 1967; the same values in Kalker, "Three-dimensional elastic bodies in rolling
// contact", 1990, Table E.3). a is the semi-axis along the rolling direction, b across it.
//
// Interpolation: linear between neighbouring rows in the table's own argument (a/b up to 1, b/a
// beyond), the quadratic through the three Poisson columns in nu; outside a/b in [0.1, 10] the end
// row (the table says nothing there). The row coordinate is kept as a number u in [0, 18] (row 0:
// a/b = 0.1, row 9: a/b = 1, row 18: b/a = 0.1), so that a contact geometry can store it.
#include <array>

namespace derail::model {

struct KalkerCoefficients {
  double c11, c22, c23, c33;
};

inline constexpr int kKalkerRows = 19;

// u in [0, 18] for an axis ratio a/b (> 0); the end rows beyond 0.1 and 10.
double kalker_row_coordinate(double a_over_b);

// The table's columns combined for one Poisson ratio (0 <= nu <= 0.5), so that a look-up in the
// tick is a linear interpolation between two rows.
class KalkerTable {
 public:
  explicit KalkerTable(double poisson_ratio);
  KalkerCoefficients at_row(double u) const;  // u as kalker_row_coordinate gives it
  KalkerCoefficients at(double a_over_b) const { return at_row(kalker_row_coordinate(a_over_b)); }

 private:
  std::array<KalkerCoefficients, kKalkerRows> rows_{};
};

// One-off evaluation (construction-time use).
KalkerCoefficients kalker_coefficients(double a_over_b, double poisson_ratio);

}  // namespace derail::model
