#include "derail/track/irregularity_csv.hpp"

#include <array>
#include <charconv>
#include <vector>

#include "derail/csv/guarded_parse.hpp"
#include "derail/csv/numeric_csv.hpp"

namespace derail::track {
namespace {

constexpr std::array<std::string_view, 5> kColumns{"distance_m", "left_lateral_mm", "right_lateral_mm",
                                                   "left_vertical_mm", "right_vertical_mm"};
constexpr csv::RowErrors kRowErrors{"wrong column count: expected 5, found ", "bad number"};

IrregularityLoadResult fail(std::string message) {
  IrregularityLoadResult r;
  r.error = std::move(message);
  return r;
}

IrregularityLoadResult parse_impl(std::string_view text, std::string_view source) {
  std::vector<double> d;
  std::array<std::vector<double>, 4> ch;
  bool have_header = false;
  csv::LineReader lines(text, csv::Separator::comma);
  csv::Line l;
  while (lines.next(l)) {
    const std::vector<std::string_view>& fields = l.fields;
    const std::string_view line = l.text;
    const std::size_t line_no = l.number;
    if (!have_header) {
      bool match = fields.size() == kColumns.size();
      for (std::size_t i = 0; match && i < kColumns.size(); ++i) match = fields[i] == kColumns[i];
      if (!match)
        return fail(csv::where(source, line_no) + "expected the header '" + std::string(kIrregularityCsvHeader) +
                    "', found '" + std::string(line) + "'");
      have_header = true;
      continue;
    }
    std::array<double, 5> v{};
    if (std::string error = csv::parse_row(l, source, kColumns, v, kRowErrors); !error.empty())
      return fail(std::move(error));
    if (!d.empty() && !(v[0] > d.back()))
      return fail(csv::where(source, line_no) + "distance " + csv::format_number(v[0]) +
                  " m is not greater than the previous " + csv::format_number(d.back()) +
                  " m (decreasing or repeated distance)");
    d.push_back(v[0]);
    for (std::size_t c = 0; c < 4; ++c) ch[c].push_back(v[c + 1] / 1000.0);  // mm -> m
  }
  if (!have_header)
    return fail(std::string(source) + ": no header (expected '" + std::string(kIrregularityCsvHeader) + "')");
  if (d.size() < 2)
    return fail(std::string(source) + ": " + std::to_string(d.size()) + " data rows, at least 2 needed");
  auto built = TrackIrregularity::from_samples(d, ch[0], ch[1], ch[2], ch[3]);
  if (!built.ok())  // cannot happen after the checks above; kept as a guard
    return fail(std::string(source) + ": row " + std::to_string(built.index + 1) + ": " +
                std::string(status_name(built.status)));
  IrregularityLoadResult r;
  r.ok = true;
  r.track = std::move(built.track);
  return r;
}

}  // namespace

IrregularityLoadResult parse_irregularity_csv(std::string_view text, std::string_view source_name) {
  return csv::parse_guarded(text, source_name, parse_impl, fail);
}

IrregularityLoadResult load_irregularity_csv(const std::string& path) {
  return csv::load_guarded(path, parse_impl, fail);
}

std::string irregularity_to_csv(const TrackIrregularity& track, std::string_view comment) {
  std::string out;
  if (!comment.empty()) {
    std::size_t pos = 0;
    while (pos <= comment.size()) {
      std::size_t end = comment.find('\n', pos);
      if (end == std::string_view::npos) end = comment.size();
      out += "# ";
      out += comment.substr(pos, end - pos);
      out += '\n';
      pos = end + 1;
    }
  }
  out += kIrregularityCsvHeader;
  out += '\n';
  for (std::size_t i = 0; i < track.size(); ++i) {
    out += csv::format_number(track.distance_at(i));
    for (double v : track.values_at(i)) {
      out += ',';
      out += csv::format_number(v * 1000.0);
    }
    out += '\n';
  }
  return out;
}

}  // namespace derail::track
