#pragma once
// The S1002 wheel profile of EN 13715 from its analytic definition: eight sections, from the field
// side A (a 1:15 cone), B (a polynomial of degree 8 through the taping line), C (degree 7, toward
// the flange root), D (the flange root, an arc of R 13 mm), E (the straight flank, 70 degrees),
// F (R 20 mm), G (the flange tip, R 12 mm, F = 28 mm at S = -55 mm) to H (R 20.5 mm down to the
// flange back at S = -70 mm). In the standard's frame (profile_curve.hpp): S from the taping line,
// + toward the field side; F(S) the radius excess, + toward the flange tip.
//
// The standard lists its coefficients to 9-10 digits, so adjacent sections meet only to about
// 1e-4 mm (C/D: 1.2e-4 mm) and 4e-5 in slope; the profile here keeps that as published.
#include <array>
#include <span>

#include "derail/profiles/profile_curve.hpp"

namespace derail::profiles {

struct S1002Section {
  char name;          // 'A' ... 'H'
  double s_begin_mm;  // toward the flange (smaller S)
  double s_end_mm;    // toward the field side
};

// A..H, from the field side to the flange back.
std::span<const S1002Section, 8> s1002_sections();

// The formula of section i (0 = A ... 7 = H) at S (mm), wherever it is defined, in mm units:
// F in mm, dF/dS, d2F/dS2 in 1/mm. For checking where the sections meet.
ProfileSample s1002_section_sample_mm(int section, double s_mm);

// Flange back: S = -70 mm. The curve's domain stops at -69.9 mm, where H is already steeper than
// 84 degrees (its tangent is vertical at -70): nothing there can touch a rail.
class S1002Wheel final : public ProfileCurve {
 public:
  double y_min_m() const override { return -0.0699; }
  double y_max_m() const override { return 0.060; }
  std::string name() const override { return "S1002"; }
  std::uint64_t fingerprint() const override;

 protected:
  ProfileSample evaluate(double y_m) const override;
};

}  // namespace derail::profiles
