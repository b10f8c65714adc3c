// libFuzzer target: measured wheel/rail profile CSVs (tools/profiles: `derail profile ... --wheel
// FILE.csv`): profiles::load_profile_csv on a file holding the fuzzed bytes, and
// parse_profile_csv on the same text.
//
// Checked, besides no crash, no leak and no UB (ASan/UBSan):
//  - the file and the text give the same result (error text aside from the name);
//  - a refused file has an error "FILE:LINE: reason" or "FILE: reason", with a line number that
//    exists in the text;
//  - an accepted profile has at least kMinProfilePoints points, y_min < y_max, finite ends, a name
//    of at most 23 characters (a contact table holds 24 bytes with its NUL), and
//    its spline evaluates to finite values (z, slope, z'') at the ends, between, and at 1000 points
//    across it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "derail/profiles/profile_csv.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = derail::fuzz::temp_path("profile.csv");
  derail::fuzz::write_file(path, text);
  const profiles::ProfileLoadResult f = profiles::load_profile_csv(path);
  const profiles::ProfileLoadResult t = profiles::parse_profile_csv(text, path);
  FUZZ_CHECK_MSG(f.ok == t.ok && f.error == t.error, "file: %s / text: %s", f.error.c_str(), t.error.c_str());
  if (!f.ok) {
    FUZZ_CHECK(f.profile == nullptr);
    fuzz::check_csv_error(f.error, path, text);
    return 0;
  }
  FUZZ_CHECK(f.profile != nullptr && f.error.empty());
  const profiles::SplineProfile& p = *f.profile;
  FUZZ_CHECK(p.size() >= profiles::kMinProfilePoints);
  FUZZ_CHECK_MSG(!p.name().empty() && p.name().size() <= 23, "profile name \"%s\"", p.name().c_str());
  const double lo = p.y_min_m(), hi = p.y_max_m();
  FUZZ_CHECK_MSG(std::isfinite(lo) && std::isfinite(hi) && lo < hi, "y from %g to %g", lo, hi);
  for (int i = 0; i <= 1000; ++i) {
    const double y = i == 1000 ? hi : lo + (hi - lo) * (i / 1000.0);
    const profiles::ProfileSample s = p.at(y);
    FUZZ_CHECK_MSG(std::isfinite(s.z_m) && std::isfinite(s.slope) && std::isfinite(s.second_derivative_1pm),
                   "evaluate(%g) = %g, %g, %g on [%g, %g]", y, s.z_m, s.slope, s.second_derivative_1pm, lo, hi);
  }
  return 0;
}
