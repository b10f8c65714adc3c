#include "derail/model/kalker_table.hpp"

namespace derail::model {
namespace {

// Kalker's table, one row per axis ratio (a/b = 0.1 ... 1.0, then b/a = 0.9 ... 0.1), columns
// nu = 0, 0.25, 0.5. At nu = 0 C11 and C22 coincide (the two directions are then alike): a
// property of the solution that a mistyped value would break (kalker_table_test checks it).
struct Row {
  std::array<double, 3> c11, c22, c23, c33;
};
constexpr std::array<Row, kKalkerRows> kTable{{
    {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}},  // a/b 0.1
    {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {0.483, 0.603, 0.809}, {3.46, 4.27, 5.66}},  // 0.2
    {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {0.607, 0.715, 0.889}, {2.49, 2.96, 3.72}},  // 0.3
    {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {0.720, 0.823, 0.977}, {2.02, 2.32, 2.77}},  // 0.4
    {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}},   // 0.5
    {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {0.930, 1.03, 1.18}, {1.56, 1.68, 1.86}},    // 0.6
    {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.50, 1.60}},     // 0.7
    {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}, {1.34, 1.37, 1.42}},     // 0.8
    {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},     // 0.9
    {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},     // 1.0
    {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}},     // b/a 0.9
    {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.10, 1.04, 0.954}},    // 0.8
    {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, 0.965, 0.852}},   // 0.7
    {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}, {1.01, 0.892, 0.751}},   // 0.6
    {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}, {0.958, 0.819, 0.650}},  // 0.5
    {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}, {0.912, 0.747, 0.549}},  // 0.4
    {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}, {0.868, 0.674, 0.446}},  // 0.3
    {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {0.828, 0.601, 0.341}},  // 0.2
    {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.795, 0.526, 0.228}},  // 0.1
}};

constexpr int kLastRow = kKalkerRows - 1;

double blend(const std::array<double, 3>& c, const std::array<double, 3>& w) {
  return w[0] * c[0] + w[1] * c[1] + w[2] * c[2];
}

double lerp(double a, double b, double f) { return a + f * (b - a); }

}  // namespace

double kalker_row_coordinate(double a_over_b) {
  // a/b rows 0 ... 9 at 0.1 ... 1.0; b/a rows 9 ... 18 at 1.0 ... 0.1.
  double u = 0.0;
  if (!(a_over_b > 0.1)) {
    u = 0.0;  // also NaN: the first row
  } else if (a_over_b <= 1.0) {
    u = (a_over_b - 0.1) * 10.0;
  } else {
    u = 9.0 + (1.0 - 1.0 / a_over_b) * 10.0;
  }
  return u > static_cast<double>(kLastRow) ? static_cast<double>(kLastRow) : u;
}

KalkerTable::KalkerTable(double nu) {
  // Lagrange weights of the quadratic through nu = 0, 0.25, 0.5.
  const std::array<double, 3> w{(nu - 0.25) * (nu - 0.5) / ((0.0 - 0.25) * (0.0 - 0.5)),
                                (nu - 0.0) * (nu - 0.5) / ((0.25 - 0.0) * (0.25 - 0.5)),
                                (nu - 0.0) * (nu - 0.25) / ((0.5 - 0.0) * (0.5 - 0.25))};
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& r = kTable[i];
    rows_[i] = {blend(r.c11, w), blend(r.c22, w), blend(r.c23, w), blend(r.c33, w)};
  }
}

KalkerCoefficients KalkerTable::at_row(double u) const {
  if (!(u > 0.0)) return rows_[0];
  if (u >= static_cast<double>(kLastRow)) return rows_[kLastRow];
  const int i = static_cast<int>(u);  // u > 0: truncation is floor
  const double f = u - static_cast<double>(i);
  const KalkerCoefficients& a = rows_[static_cast<std::size_t>(i)];
  const KalkerCoefficients& b = rows_[static_cast<std::size_t>(i) + 1];
  return {lerp(a.c11, b.c11, f), lerp(a.c22, b.c22, f), lerp(a.c23, b.c23, f), lerp(a.c33, b.c33, f)};
}

KalkerCoefficients kalker_coefficients(double a_over_b, double poisson_ratio) {
  return KalkerTable(poisson_ratio).at(a_over_b);
}

}  // namespace derail::model
