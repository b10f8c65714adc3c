#include "derail/profiles/profile_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "derail/csv/guarded_parse.hpp"
#include "derail/csv/numeric_csv.hpp"

namespace derail::profiles {
namespace {

constexpr std::array<std::string_view, 2> kColumns{"y_mm", "z_mm"};
constexpr csv::RowErrors kRowErrors{"expected 2 columns (y_mm, z_mm), found ", "not a number"};

std::string mm(double v) { return csv::format_number(v) + " mm"; }

ProfileLoadResult fail(std::string message) {
  ProfileLoadResult r;
  r.error = std::move(message);
  return r;
}

std::string base_name(std::string_view source) {
  const std::size_t slash = source.find_last_of('/');
  std::string_view b = slash == std::string_view::npos ? source : source.substr(slash + 1);
  const std::size_t dot = b.find_last_of('.');
  if (dot != std::string_view::npos && dot > 0) b = b.substr(0, dot);
  return std::string(b.substr(0, 23));
}

ProfileLoadResult parse_impl(std::string_view text, std::string_view source) {
  std::vector<double> y, z;
  bool seen_first = false;  // the first non-comment line (header or data) has been read
  int order = 0;            // +1 increasing, -1 decreasing y, 0 not known yet
  csv::LineReader lines(text, csv::Separator::any);
  csv::Line l;
  while (lines.next(l)) {
    const std::vector<std::string_view>& fields = l.fields;
    const std::size_t line_no = l.number;
    double probe = 0.0;
    if (!seen_first && !fields.empty() && !csv::parse_number(fields[0], probe)) {
      seen_first = true;  // a header line
      continue;
    }
    seen_first = true;
    std::array<double, 2> v{};
    if (std::string error = csv::parse_row(l, source, kColumns, v, kRowErrors); !error.empty())
      return fail(std::move(error));
    if (!(std::fabs(v[0]) <= kMaxProfileY_mm))
      return fail(csv::where(source, line_no) + "column 1 (y_mm): " + mm(v[0]) + " is outside -" +
                  csv::format_number(kMaxProfileY_mm) + " ... " + mm(kMaxProfileY_mm) +
                  " (a profile spans tens of mm)");
    if (!(std::fabs(v[1]) <= kMaxProfileZ_mm))
      return fail(csv::where(source, line_no) + "column 2 (z_mm): " + mm(v[1]) + " is outside -" +
                  csv::format_number(kMaxProfileZ_mm) + " ... " + mm(kMaxProfileZ_mm) +
                  " (a profile spans tens of mm)");
    if (y.size() >= kMaxProfilePoints)
      return fail(csv::where(source, line_no) + "more than " + std::to_string(kMaxProfilePoints) + " points");
    if (!y.empty()) {
      const int step = v[0] > y.back() ? 1 : v[0] < y.back() ? -1 : 0;
      if (step == 0)
        return fail(csv::where(source, line_no) + "y = " + mm(v[0]) +
                    " repeats the previous point's (y must be strictly monotonic)");
      if (order != 0 && step != order)
        return fail(csv::where(source, line_no) + "y = " + mm(v[0]) + " after " + mm(y.back()) +
                    " turns back: y must be " + (order > 0 ? "strictly increasing" : "strictly decreasing") +
                    " like the rows before");
      order = step;
    }
    y.push_back(v[0]);
    z.push_back(v[1]);
  }
  if (y.size() < kMinProfilePoints)
    return fail(std::string(source) + ": " + std::to_string(y.size()) + " points, at least " +
                std::to_string(kMinProfilePoints) + " needed");
  if (order < 0) {
    std::reverse(y.begin(), y.end());
    std::reverse(z.begin(), z.end());
  }
  for (double& v : y) v /= 1000.0;  // mm -> m
  for (double& v : z) v /= 1000.0;
  ProfileLoadResult r;
  r.ok = true;
  r.profile = std::make_shared<const SplineProfile>(std::move(y), std::move(z), base_name(source));
  return r;
}

}  // namespace

ProfileLoadResult parse_profile_csv(std::string_view text, std::string_view source_name) {
  return csv::parse_guarded(text, source_name, parse_impl, fail);
}

ProfileLoadResult load_profile_csv(const std::string& path) { return csv::load_guarded(path, parse_impl, fail); }

}  // namespace derail::profiles
