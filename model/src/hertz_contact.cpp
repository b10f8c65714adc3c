#include "derail/model/hertz_contact.hpp"

#include <cmath>

#include "derail/model/deterministic_math.hpp"
#include "derail/model/physical_constants.hpp"

namespace derail::model {

double elliptic_k(double k) {
  double a = 1.0;
  double b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 12; ++i) {  // quadratic convergence: 12 rounds is far past double precision
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return kPi / (2.0 * a);
}

double elliptic_e(double k) {
  // E = K (1 - sum 2^(n-1) c_n^2), c_0 = k, c_{n+1} = (a_n - b_n)/2.
  double a = 1.0;
  double b = std::sqrt(1.0 - k * k);
  double c = k;
  double sum = 0.5 * c * c;
  double weight = 0.5;
  for (int i = 0; i < 12; ++i) {
    const double an = 0.5 * (a + b);
    c = 0.5 * (a - b);
    b = std::sqrt(a * b);
    a = an;
    weight *= 2.0;
    sum += weight * c * c;
  }
  return kPi / (2.0 * a) * (1.0 - sum);
}

double contact_modulus_Pa(double youngs_modulus_Pa, double poisson_ratio) {
  return youngs_modulus_Pa / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
}

HertzContact hertz_contact(double normal_load_N, double A, double B, double e_star) {
  // The long semi-axis lies along the smaller curvature. With c1 the smaller and c2 the larger
  // curvature, c2/c1 = ((1/k^2) E(e) - K(e)) / (K(e) - E(e)), k = short/long, e^2 = 1 - k^2
  // (Johnson, Contact Mechanics, 3.69). Solve for e by bisection.
  const double c_small = A < B ? A : B;
  const double c_large = A < B ? B : A;
  const double ratio = c_large / c_small;
  if (ratio < 1.0 + 1e-9) {
    // Circular contact (the elliptic form cancels badly as e -> 0): a = (3 N / (8 E* A))^(1/3).
    const double radius = deterministic_cbrt(3.0 * normal_load_N / (8.0 * e_star * c_small));
    return {{radius, radius}, 2.0 * c_small * radius * radius};
  }
  auto curvature_ratio = [](double e) {
    const double k2 = 1.0 - e * e;
    const double K = elliptic_k(e);
    const double E = elliptic_e(e);
    return (E / k2 - K) / (K - E);
  };
  double lo = 1e-6;
  double hi = 1.0 - 1e-12;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (curvature_ratio(mid) < ratio)
      lo = mid;
    else
      hi = mid;
  }
  const double e = 0.5 * (lo + hi);
  const double K = elliptic_k(e);
  const double E = elliptic_e(e);
  // From Johnson 3.69: c_small = 3 N (K - E) / (2 pi E* long^3 e^2); 3.70: the approach.
  const double long_axis = deterministic_cbrt(3.0 * normal_load_N * (K - E) / (2.0 * kPi * e_star * e * e * c_small));
  const double short_axis = long_axis * std::sqrt(1.0 - e * e);
  const double approach = 3.0 * normal_load_N * K / (2.0 * kPi * long_axis * e_star);
  if (A <= B) return {{long_axis, short_axis}, approach};
  return {{short_axis, long_axis}, approach};
}

HertzEllipse hertz_ellipse(double normal_load_N, double wheel_radius_m, double rail_crown_radius_m,
                           double youngs_modulus_Pa, double poisson_ratio) {
  // Relative curvatures: A along x (wheel rolling radius), B along y (rail crown); the cone has
  // no transverse curvature and the rail none along x.
  return hertz_contact(normal_load_N, 0.5 / wheel_radius_m, 0.5 / rail_crown_radius_m,
                       contact_modulus_Pa(youngs_modulus_Pa, poisson_ratio))
      .ellipse;
}

CreepCoefficients creep_coefficients(const HertzEllipse& e, double youngs_modulus_Pa, double poisson_ratio) {
  const double G = youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio));
  const KalkerCoefficients c = kalker_coefficients(e.a_m / e.b_m, poisson_ratio);
  const double ab = e.a_m * e.b_m;
  return {G * ab * c.c11, G * ab * c.c22, G * ab * std::sqrt(ab) * c.c23, G * ab * ab * c.c33};
}

}  // namespace derail::model
