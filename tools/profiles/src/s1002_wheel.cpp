#include "derail/profiles/s1002_wheel.hpp"

#include <cmath>
#include <string_view>

#include "derail/model/contact_table.hpp"
#include "derail/model/fnv1a.hpp"

namespace derail::profiles {
namespace {

constexpr std::array<S1002Section, 8> kSections{{
    {'A', 32.15796, 60.0},
    {'B', -26.0, 32.15796},
    {'C', -35.0, -26.0},
    {'D', -38.426669071, -35.0},
    {'E', -39.764473993, -38.426669071},
    {'F', -49.662510381, -39.764473993},
    {'G', -62.764705882, -49.662510381},
    {'H', -70.0, -62.764705882},
}};

// Polynomial sum c[k] S^k with its first two derivatives (Horner; fixed order).
template <std::size_t N>
ProfileSample polynomial(const std::array<double, N>& c, double s) {
  double v = c[N - 1], d1 = 0.0, d2 = 0.0;
  for (std::size_t k = N - 1; k-- > 0;) {
    d2 = d2 * s + 2.0 * d1;
    d1 = d1 * s + v;
    v = v * s + c[k];
  }
  return {v, d1, d2};
}

// sign * sqrt(R^2 - (S + c)^2) + offset: an arc of radius R centred at S = -c.
ProfileSample arc(double offset, double sign, double radius, double centre_offset, double s) {
  const double d = s + centre_offset;
  const double root = std::sqrt(radius * radius - d * d);
  return {offset + sign * root, -sign * d / root, -sign * radius * radius / (root * root * root)};
}

// Section B: F = -BB S + CB S^2 - DB S^3 + EB S^4 - FB S^5 + GB S^6 - HB S^7 + IB S^8.
constexpr std::array<double, 9> kB{0.0,
                                   -3.358537058e-2,
                                   1.565681624e-3,
                                   -2.810427944e-5,
                                   5.844240864e-8,
                                   -1.562379023e-8,
                                   5.309217349e-15,
                                   -5.957839843e-12,
                                   2.646656573e-13};
// Section C: F = -(AC + BC S + CC S^2 + DC S^3 + EC S^4 + FC S^5 + GC S^6 + HC S^7).
constexpr std::array<double, 8> kC{-4.320221063e3,  -1.038384026e3,  -1.065501873e2,  -6.051367875,
                                   -2.054332446e-1, -4.169739389e-3, -4.687195829e-5, -2.252755540e-7};

}  // namespace

std::span<const S1002Section, 8> s1002_sections() { return kSections; }

ProfileSample s1002_section_sample_mm(int section, double s) {
  switch (section) {
    case 0: return {1.364323640 - 0.066666667 * s, -0.066666667, 0.0};
    case 1: return polynomial(kB, s);
    case 2: return polynomial(kC, s);
    case 3: return arc(16.446, -1.0, 13.0, 26.210665, s);
    case 4: return {-93.576667419 - 2.747477419 * s, -2.747477419, 0.0};
    case 5: return arc(8.834924130, 1.0, 20.0, 58.558326413, s);
    case 6: return arc(16.0, 1.0, 12.0, 55.0, s);
    default: return arc(9.519259302, 1.0, 20.5, 49.5, s);
  }
}

std::uint64_t S1002Wheel::fingerprint() const {
  constexpr std::string_view kId = "S1002 EN 13715 analytic sections A-H";
  return model::fnv1a64(std::span(reinterpret_cast<const std::uint8_t*>(kId.data()), kId.size()));
}

ProfileSample S1002Wheel::evaluate(double y_m) const {
  const double s = y_m * 1000.0;
  int section = 7;
  for (int i = 0; i < 8; ++i) {
    if (s >= kSections[static_cast<std::size_t>(i)].s_begin_mm) {
      section = i;
      break;
    }
  }
  const ProfileSample mm = s1002_section_sample_mm(section, s);
  return {mm.z_m / 1000.0, mm.slope, mm.second_derivative_1pm * 1000.0};
}

}  // namespace derail::profiles
