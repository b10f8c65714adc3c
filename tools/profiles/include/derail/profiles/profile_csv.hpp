#pragma once
// A measured wheel or rail profile from a two-column text file, in mm, interpolated by a natural
// cubic spline (spline_profile.hpp).
//
//   # comments ('#') and blank lines anywhere
//   y_mm,z_mm            <- one optional header line before the data (any text not a number)
//   -69.5,12.4
//   ...
// - Columns separated by ',', ';' or white space; exactly two per line: y and z in mm, in the
//   frames of profile_curve.hpp (wheel: y from the taping line + toward the field side, z the
//   radius excess + toward the flange tip; rail: y + toward the field side, z up).
// - y strictly monotonic (increasing, or decreasing: then reversed); at least 4 points, at most
//   kMaxProfilePoints.
// - |y| <= kMaxProfileY_mm, |z| <= kMaxProfileZ_mm: a wheel or rail profile spans tens of mm (S1002
//   -70 ... +60 mm, 60E1's head 72 mm wide); the contact search and the track placement scan the
//   span at a fixed step, so the bounds keep their time and memory bounded.
// - Numbers in decimal or exponent notation; "nan", "inf" and any other text are errors.
// Errors name the file, the line (1-based, comments counted) and the reason, e.g.
//   "wheel.csv:12: column 2 (z_mm): not a number '1.2.3'"
// No exception escapes these functions.
#include <memory>
#include <string>
#include <string_view>

#include "derail/profiles/spline_profile.hpp"

namespace derail::profiles {

inline constexpr std::size_t kMinProfilePoints = 4;
inline constexpr std::size_t kMaxProfilePoints = 20000;  // measured profiles: ~100 ... 2000 points
inline constexpr double kMaxProfileY_mm = 200.0;
inline constexpr double kMaxProfileZ_mm = 100.0;

struct ProfileLoadResult {
  bool ok = false;
  std::shared_ptr<const SplineProfile> profile;
  std::string error;  // "FILE:LINE: reason" or "FILE: reason" when !ok
};

ProfileLoadResult load_profile_csv(const std::string& path);
// `source_name` names the text in errors; the profile is named after its base name, extension dropped.
ProfileLoadResult parse_profile_csv(std::string_view text, std::string_view source_name);

}  // namespace derail::profiles
