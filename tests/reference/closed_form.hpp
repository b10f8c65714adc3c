#pragma once
// Independent analytical results the model is checked against (docs/physics.md, "Closed-form checks").
// Nothing here calls the model.
#include <cmath>

namespace derail::reference {

inline constexpr double kGravity_mps2 = 9.80665;
inline constexpr double kPi = 3.14159265358979323846;

// Klingel: kinematic wavelength of a free coned wheelset, L = 2 pi sqrt(r0 a / lambda).
inline double klingel_wavelength_m(double r0_m, double half_contact_spacing_m, double conicity) {
  return 2.0 * kPi * std::sqrt(r0_m * half_contact_spacing_m / conicity);
}

// Unbalanced lateral acceleration in the track plane, V^2 kappa cos(phi) - g sin(phi).
inline double unbalanced_lateral_acceleration_mps2(double speed_mps, double curvature_per_m, double cant_rad) {
  return speed_mps * speed_mps * curvature_per_m * std::cos(cant_rad) - kGravity_mps2 * std::sin(cant_rad);
}

// Balance speed on a canted curve: V^2 = g R tan(phi).
inline double balance_speed_mps(double radius_m, double cant_rad) {
  return std::sqrt(kGravity_mps2 * radius_m * std::tan(cant_rad));
}

// Pure-rolling lateral offset on a curve, y = a r0 kappa / lambda (toward the outer rail).
inline double pure_rolling_offset_m(double half_contact_spacing_m, double r0_m, double curvature_per_m,
                                    double conicity) {
  return half_contact_spacing_m * r0_m * curvature_per_m / conicity;
}

// Amplification factor of classical RK4 for y' = lambda y over one step: R(z), z = lambda h.
struct Complex {
  double re, im;
};
inline Complex rk4_amplification(double re, double im) {
  // R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, by Horner: 1 + z(1 + z/2(1 + z/3(1 + z/4))).
  auto mul = [](Complex a, Complex b) { return Complex{a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; };
  const Complex z{re, im};
  Complex acc{1.0 + re / 4.0, im / 4.0};
  acc = mul(acc, {re / 3.0, im / 3.0});
  acc.re += 1.0;
  acc = mul(acc, {re / 2.0, im / 2.0});
  acc.re += 1.0;
  acc = mul(acc, z);
  acc.re += 1.0;
  return acc;
}

}  // namespace derail::reference
