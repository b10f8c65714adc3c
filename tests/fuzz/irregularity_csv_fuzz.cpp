// libFuzzer target: track irregularity CSVs (track/: measured geometry for `derail simulate
// --track-csv` and the HIL): track::load_irregularity_csv on a file holding the fuzzed bytes, and
// parse_irregularity_csv on the same text.
//
// Checked, besides no crash, no leak and no UB (ASan/UBSan):
//  - the file and the text give the same result;
//  - a refused file has an error "FILE:LINE: reason" or "FILE: reason", with a line number that
//    exists in the text, and nothing half-read (an empty track);
//  - an accepted track has at least 2 points, strictly increasing finite distances, finite values;
//    sample() is finite before, on, between and after its points; irregularity_to_csv() reads back
//    to a track with the same grid and values within a rounding of the mm -> m conversion.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "derail/track/irregularity_csv.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

bool close(double a, double b) { return a == b || std::fabs(a - b) <= 1e-12 * std::fmax(std::fabs(a), std::fabs(b)); }

void check_samples(const track::TrackIrregularity& t) {
  const double first = t.distance_at(0), last = t.distance_at(t.size() - 1);
  for (int i = -2; i <= 1002; ++i) {
    const double s = first + (last - first) * (i / 1000.0);
    const track::TrackIrregularity::Sample x = t.sample(s);
    for (int c = 0; c < track::TrackIrregularity::kChannels; ++c)
      FUZZ_CHECK_MSG(std::isfinite(x.value_m[c]) && std::isfinite(x.slope[c]), "sample(%g) channel %d: %g, %g", s, c,
                     x.value_m[c], x.slope[c]);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = derail::fuzz::temp_path("track.csv");
  derail::fuzz::write_file(path, text);
  const track::IrregularityLoadResult f = track::load_irregularity_csv(path);
  const track::IrregularityLoadResult t = track::parse_irregularity_csv(text, path);
  FUZZ_CHECK_MSG(f.ok == t.ok && f.error == t.error, "file: %s / text: %s", f.error.c_str(), t.error.c_str());
  if (!f.ok) {
    FUZZ_CHECK(f.track.empty());
    fuzz::check_csv_error(f.error, path, text);
    return 0;
  }
  FUZZ_CHECK(f.error.empty());
  const track::TrackIrregularity& tr = f.track;
  FUZZ_CHECK(!tr.empty() && tr.size() >= 2);
  for (std::size_t i = 0; i < tr.size(); ++i) {
    FUZZ_CHECK(std::isfinite(tr.distance_at(i)));
    if (i > 0) FUZZ_CHECK_MSG(tr.distance_at(i) > tr.distance_at(i - 1), "distance %zu not increasing", i);
    for (const double v : tr.values_at(i)) FUZZ_CHECK(std::isfinite(v));
  }
  check_samples(tr);
  const std::string csv = track::irregularity_to_csv(tr, "fuzz");
  const track::IrregularityLoadResult back = track::parse_irregularity_csv(csv, "written.csv");
  FUZZ_CHECK_MSG(back.ok, "irregularity_to_csv does not read back: %s", back.error.c_str());
  FUZZ_CHECK(back.track.size() == tr.size());
  for (std::size_t i = 0; i < tr.size(); ++i) {
    FUZZ_CHECK(back.track.distance_at(i) == tr.distance_at(i));
    for (int c = 0; c < track::TrackIrregularity::kChannels; ++c)
      FUZZ_CHECK_MSG(close(back.track.values_at(i)[c], tr.values_at(i)[c]),
                     "point %zu channel %d: %.17g read back as %.17g", i, c, tr.values_at(i)[c],
                     back.track.values_at(i)[c]);
  }
  return 0;
}
