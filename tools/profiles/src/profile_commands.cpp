#include "derail/profiles/profile_commands.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "derail/files/atomic_file.hpp"
#include "derail/files/output_file.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/profiles/equivalent_conicity.hpp"
#include "derail/profiles/profile_choice.hpp"

namespace derail::profiles {
namespace {

constexpr double kDegPerRad = 180.0 / model::kPi;

bool finite(double v) { return std::isfinite(v); }

// The touching point first, then the other present one (-1 if none).
std::array<int, 2> by_gap(const model::WheelContact& w) {
  const int t = model::touching_point(w);
  int other = -1;
  for (int k = 0; k < model::kContactPointsPerWheel; ++k)
    if (k != t && w.has(k)) other = k;
  return {t, other};
}

void append_point(std::string& s, const model::ContactPoint& p, bool with_gap) {
  if (with_gap) s += fmt::format(",{:.6f}", p.gap_m * 1000.0);
  s += fmt::format(",{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}", p.wheel_lateral_m * 1000.0,
                   p.rail_lateral_m * 1000.0, p.track_lateral_m * 1000.0, p.rolling_radius_m * 1000.0,
                   p.contact_angle_rad * kDegPerRad, p.wheel_longitudinal_curvature_1pm,
                   p.wheel_transverse_curvature_1pm, p.rail_transverse_curvature_1pm);
}

constexpr const char* kPointColumns[] = {"wheel_y_mm",
                                         "rail_y_mm",
                                         "track_y_mm",
                                         "rolling_radius_mm",
                                         "contact_angle_deg",
                                         "wheel_long_curvature_1pm",
                                         "wheel_trans_curvature_1pm",
                                         "rail_trans_curvature_1pm"};

std::string mm_text(double v_mm) { return fmt::format("{:g} mm", v_mm); }

}  // namespace

std::string contact_table_csv_header() {
  std::string h = "y_mm,roll_mrad,vertical_mm,delta_r_mm";
  for (const char* side : {"left", "right"}) {
    h += fmt::format(",{}_points_count", side);
    for (const char* c : kPointColumns) h += fmt::format(",{}_{}", side, c);
    h += fmt::format(",{}_second_gap_mm", side);
    for (const char* c : kPointColumns) h += fmt::format(",{}_second_{}", side, c);
  }
  return h;
}

std::string contact_table_csv(const model::ContactTable& t) {
  std::string s = contact_table_csv_header() + "\n";
  for (int i = 0; i < t.row_count; ++i) {
    const model::ContactTableRow& row = t.rows[static_cast<std::size_t>(i)];
    s += fmt::format("{:.4f},{:.6f},{:.6f},{:.6f}", t.y_at(i) * 1000.0, row.roll_rad * 1000.0, row.vertical_m * 1000.0,
                     rolling_radius_difference_m(row) * 1000.0);
    for (const model::WheelContact& w : row.wheel) {
      const std::array<int, 2> k = by_gap(w);
      s += fmt::format(",{}", (k[0] >= 0) + (k[1] >= 0));
      if (k[0] >= 0)
        append_point(s, w.point[static_cast<std::size_t>(k[0])], false);
      else
        s += ",,,,,,,,";
      if (k[1] >= 0)
        append_point(s, w.point[static_cast<std::size_t>(k[1])], true);
      else
        s += ",,,,,,,,,";
    }
    s += '\n';
  }
  return s;
}

std::string validate(const ProfileGeometryOptions& o) {
  // Rails lean toward the track centre (1:20, 1:30, 1:40); a negative N would lean them outward,
  // and past 1:1000 a rail is upright (0).
  if (!finite(o.inclination) || (o.inclination != 0.0 && !(o.inclination >= 5.0 && o.inclination <= 1000.0)))
    return "--inclination: " + fmt::format("{:g}", o.inclination) +
           " is not 1:N with 5 <= N <= 1000 (or 0 for upright rails)";
  if (!finite(o.gauge_mm) || o.gauge_mm < 500.0 || o.gauge_mm > 2500.0)
    return "--gauge-mm: " + mm_text(o.gauge_mm) + " is outside 500 ... 2500 mm";
  if (!finite(o.gauge_depth_mm) || o.gauge_depth_mm < 0.0 || o.gauge_depth_mm >= 50.0)
    return "--gauge-depth-mm: " + mm_text(o.gauge_depth_mm) + " is outside 0 ... 50 mm";
  if (!finite(o.flange_back_mm) || o.flange_back_mm < 300.0 || o.flange_back_mm >= o.gauge_mm)
    return "--flange-back-mm: " + mm_text(o.flange_back_mm) + " must be above 300 mm and below the gauge";
  if (!finite(o.radius_mm) || o.radius_mm < 100.0 || o.radius_mm > 2000.0)
    return "--radius-mm: " + mm_text(o.radius_mm) + " is outside 100 ... 2000 mm";
  if (!finite(o.step_mm) || !(o.step_mm >= 0.001 && o.step_mm <= 1.0))
    return "--step-mm: " + mm_text(o.step_mm) + " is outside 0.001 ... 1 mm";
  if (!finite(o.y_max_mm) || !(o.y_max_mm >= 0.0 && o.y_max_mm <= 40.0))
    return "--y-max-mm: " + mm_text(o.y_max_mm) + " is outside 0 ... 40 mm";
  const double rows = 2.0 * std::round(o.y_max_mm / o.step_mm) + 1.0;
  if (rows > model::kContactTableMaxRows)
    return fmt::format(
        "--y-max-mm / --step-mm: {:.0f} rows, more than the table's {} (widen the step or narrow the range)", rows,
        model::kContactTableMaxRows);
  if (!finite(o.two_point_gap_mm) || !(o.two_point_gap_mm >= 0.0 && o.two_point_gap_mm <= 5.0))
    return "--two-point-gap-mm: " + mm_text(o.two_point_gap_mm) + " is outside 0 ... 5 mm";
  return "";
}

GeometryBuild build_from_options(const ProfileGeometryOptions& o) {
  GeometryBuild g;
  // A profile's error names its option: "--wheel W.csv:2: column 1 (y_mm): ...".
  const auto named = [](const char* option, const std::string& e) {
    return e.rfind("--", 0) == 0 ? e : option + (" " + e);
  };
  const ProfileChoice wheel = choose_wheel_profile(o.wheel);
  if (!wheel.ok()) {
    g.error = named("--wheel", wheel.error);
    return g;
  }
  const ProfileChoice rail = choose_rail_profile(o.rail);
  if (!rail.ok()) {
    g.error = named("--rail", rail.error);
    return g;
  }
  TrackParams p;
  p.rail_inclination = o.inclination == 0.0 ? 0.0 : 1.0 / o.inclination;
  p.gauge_m = o.gauge_mm / 1000.0;
  p.gauge_depth_m = o.gauge_depth_mm / 1000.0;
  p.flange_back_spacing_m = o.flange_back_mm / 1000.0;
  p.nominal_radius_m = o.radius_mm / 1000.0;
  const WheelsetTrackResult placed = place_wheelset(wheel.curve, rail.curve, p);
  if (!placed.ok) {
    g.error = placed.error;
    return g;
  }
  ContactTableOptions t;
  t.y_max_m = o.y_max_mm / 1000.0;
  t.y_step_m = o.step_mm / 1000.0;
  t.search.two_point_gap_m = o.two_point_gap_mm / 1000.0;
  g.table = build_contact_table(placed.track, t);
  if (!g.table.ok) g.error = g.table.error;
  return g;
}

int run_profile_table(const ProfileTableOptions& o, std::FILE* out, std::FILE* err) {
  if (const std::string e = validate(o.geometry); !e.empty()) {
    fmt::print(err, "derail profile table: {}\n", e);
    return 2;
  }
  if (o.out == "-") {
    fmt::print(err, "derail profile table: --out: the binary table goes to a file, not to standard output\n");
    return 2;
  }
  const GeometryBuild g = build_from_options(o.geometry);
  if (!g.error.empty()) {  // bad input (a profile, the geometry): status 2, as an option's
    fmt::print(err, "derail profile table: {}\n", g.error);
    return 2;
  }
  const model::ContactTable& t = *g.table.table;
  if (!o.out.empty()) {
    std::string bytes(model::contact_table_bytes(t.row_count), '\0');
    const model::ContactTableStatus s =
        model::serialize_contact_table(t, std::span(reinterpret_cast<std::uint8_t*>(bytes.data()), bytes.size()));
    if (s != model::ContactTableStatus::ok) {
      fmt::print(err, "derail profile table: {}: {}\n", o.out, model::contact_table_status_name(s));
      return 1;
    }
    if (const std::string e = files::write_file_atomically(o.out, bytes); !e.empty()) {
      fmt::print(err, "derail profile table: {}\n", e);
      return 1;
    }
  }
  if (!o.csv.empty()) {
    // "-": standard output, written and checked; else the file, whole or not at all.
    if (const std::string e = files::write_output(o.csv, contact_table_csv(t), out); !e.empty()) {
      fmt::print(err, "derail profile table: --csv {}\n", e);
      return 1;
    }
  }
  // A summary unless the CSV itself went to standard output.
  const ContactTableSummary s = summarize_contact_table(t);
  std::string summary = fmt::format(
      "{} on {} 1:{:g}, gauge {:g} mm, flange back {:g} mm, r0 {:g} mm: {} rows, {:g} ... {:g} mm by {:g} mm\n",
      t.wheel_profile.data(), t.rail_profile.data(), o.geometry.inclination, o.geometry.gauge_mm,
      o.geometry.flange_back_mm, o.geometry.radius_mm, t.row_count, t.y_min_m() * 1000.0, t.y_max_m() * 1000.0,
      t.y_step_m * 1000.0);
  summary += fmt::format(
      "contact half-spacing e0 {:.3f} mm; flange contact (touching angle >= 45 deg) from y = {:.2f} mm; "
      "largest contact angle {:.2f} deg at y = {:.2f} mm; {} rows with a second point on the left wheel (y >= 0)\n",
      t.params.contact_half_spacing_m * 1000.0, s.flange_contact_y_m * 1000.0, s.largest_contact_angle_rad * kDegPerRad,
      s.largest_contact_angle_y_m * 1000.0, s.two_point_rows);
  if (!o.out.empty()) summary += fmt::format("{}: {} bytes\n", o.out, model::contact_table_bytes(t.row_count));
  if (o.csv == "-") {
    fmt::print(err, "{}", summary);
  } else if (const std::string e = files::write_output("-", summary, out); !e.empty()) {
    fmt::print(err, "derail profile table: {}\n", e);
    return 1;
  }
  return 0;
}

int run_profile_conicity(const ProfileConicityOptions& o, std::FILE* out, std::FILE* err) {
  if (const std::string e = validate(o.geometry); !e.empty()) {
    fmt::print(err, "derail profile conicity: {}\n", e);
    return 2;
  }
  std::vector<double> amplitudes = o.amplitudes_mm;
  if (amplitudes.empty()) amplitudes = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  for (const double a : amplitudes) {
    if (!finite(a) || !(a > 0.0) || a > o.geometry.y_max_mm) {
      fmt::print(
          err,
          "derail profile conicity: --amplitude-mm: {:g} mm is not in (0, {:g}] mm (the table's range, --y-max-mm)\n",
          a, o.geometry.y_max_mm);
      return 2;
    }
  }
  const GeometryBuild g = build_from_options(o.geometry);
  if (!g.error.empty()) {  // bad input (a profile, the geometry): status 2, as an option's
    fmt::print(err, "derail profile conicity: {}\n", g.error);
    return 2;
  }
  const DeltaRFunction dr = DeltaRFunction::from_table(*g.table.table);
  std::string csv = "amplitude_mm,equivalent_conicity,equivalent_conicity_harmonic\n";
  for (const double a : amplitudes) {
    const ConicityResult integ = equivalent_conicity(dr, a / 1000.0, ConicityMethod::nonlinear_integration);
    const ConicityResult harm = equivalent_conicity(dr, a / 1000.0, ConicityMethod::harmonic_linearisation);
    if (!integ.ok || !harm.ok) {
      fmt::print(err, "derail profile conicity: {}\n", integ.ok ? harm.error : integ.error);
      return 1;
    }
    csv += fmt::format("{:g},{:.4f},{:.4f}\n", a, integ.conicity, harm.conicity);
  }
  if (const std::string e = files::write_output("-", csv, out); !e.empty()) {
    fmt::print(err, "derail profile conicity: {}\n", e);
    return 1;
  }
  return 0;
}

}  // namespace derail::profiles
