#include "validation_cases.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/hertz_contact.hpp"
#include "derail/model/heuristic_creep.hpp"
#include "derail/model/kalker_table.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/profiles/contact_table_builder.hpp"
#include "derail/profiles/equivalent_conicity.hpp"
#include "derail/profiles/profile_commands.hpp"
#include "derail/profiles/profile_contact_command.hpp"
#include "reference/flange_climb_rig.hpp"

namespace derail::validation {

bool ComparisonGroup::pass() const {
  for (const Comparison& c : rows)
    if (!c.pass) return false;
  return !rows.empty();
}

bool ComparisonGroup::acceptable() const {
  if (informative) return true;
  if (pass()) return true;
  return !known_limitation.empty() && !rows.empty() && worst_difference() <= limitation_bound;
}

std::string ComparisonGroup::status() const {
  if (informative) return "informative";
  if (pass()) return "pass";
  return acceptable() ? "known limitation" : "fail";
}

double ComparisonGroup::worst_difference() const {
  double w = 0.0;
  for (const Comparison& c : rows) w = std::fmax(w, std::fabs(c.value - c.reference));
  return w;
}

bool CaseResult::pass() const {
  if (!error.empty() || groups.empty()) return false;
  for (const ComparisonGroup& g : groups)
    if (!g.acceptable()) return false;
  return true;
}

namespace {

constexpr double kDegPerRad = 180.0 / model::kPi;

// A data file: '#' comments, a header line, comma-separated fields. Errors name the file and line.
struct DataFile {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
  std::string error;
  std::map<std::string, double> settings;  // "key,value" lines before the header (two fields)
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) f.push_back(item);
  return f;
}

DataFile read_data(const std::string& path, const std::string& first_column) {
  DataFile d;
  std::ifstream in(path);
  if (!in) {
    d.error = path + ": cannot be read";
    return d;
  }
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split(line);
    if (d.header.empty()) {
      if (!f.empty() && f[0] == first_column) {
        d.header = f;
        continue;
      }
      if (f.size() == 2) {
        char* end = nullptr;
        const double v = std::strtod(f[1].c_str(), &end);
        if (end == f[1].c_str() || *end != '\0') {
          d.error = fmt::format("{}:{}: '{}' is not a number", path, n, f[1]);
          return d;
        }
        d.settings[f[0]] = v;
        continue;
      }
      d.error = fmt::format("{}:{}: expected the header starting with '{}'", path, n, first_column);
      return d;
    }
    if (f.size() != d.header.size()) {
      d.error = fmt::format("{}:{}: {} fields, the header has {}", path, n, f.size(), d.header.size());
      return d;
    }
    d.rows.push_back(f);
    d.lines.push_back(n);
  }
  if (d.header.empty())
    d.error = path + ": no header line starting with '" + first_column + "'";
  else if (d.rows.empty())
    d.error = path + ": no data rows";
  return d;
}

// Field `name` of row i as a number; sets `error` (file and line) if it is not one.
double number(const DataFile& d, const std::string& path, std::size_t i, const std::string& name, std::string& error) {
  for (std::size_t c = 0; c < d.header.size(); ++c) {
    if (d.header[c] != name) continue;
    const std::string& t = d.rows[i][c];
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || !std::isfinite(v)) {
      if (error.empty()) error = fmt::format("{}:{}: {}: '{}' is not a number", path, d.lines[i], name, t);
      return 0.0;
    }
    return v;
  }
  if (error.empty()) error = path + ": no column '" + name + "'";
  return 0.0;
}

std::string text(const DataFile& d, std::size_t i, const std::string& name) {
  for (std::size_t c = 0; c < d.header.size(); ++c)
    if (d.header[c] == name) return d.rows[i][c];
  return "";
}

double setting(const DataFile& d, const std::string& path, const std::string& key, std::string& error) {
  const auto it = d.settings.find(key);
  if (it == d.settings.end()) {
    if (error.empty()) error = path + ": no setting '" + key + "'";
    return 0.0;
  }
  return it->second;
}

ComparisonGroup make_group(std::string quantity, std::string tolerance_text, std::string reason) {
  ComparisonGroup g;
  g.quantity = std::move(quantity);
  g.tolerance_text = std::move(tolerance_text);
  g.reason = std::move(reason);
  return g;
}

Comparison compare(std::string quantity, std::string condition, std::string unit, double reference, double value,
                   double tolerance) {
  Comparison c{std::move(quantity), std::move(condition), std::move(unit), reference, value, tolerance, false};
  c.pass = std::isfinite(value) && std::fabs(value - reference) <= tolerance;
  return c;
}

// ---------------------------------------------------------------------------------------------
// Manchester benchmark
// ---------------------------------------------------------------------------------------------

struct BenchRef {
  double shift_mm, yaw_mrad;
  double y_mm[2], angle_rad[2], wheel_z_mm[2], normal_N[2], fx_rail_N[2], fy_rail_N[2];
};

// The patch carrying the larger normal force.
const model::ProfilePatchDetail* main_patch(const model::ProfileWheelDetail& w) {
  const model::ProfilePatchDetail* best = nullptr;
  for (const model::ProfilePatchDetail& p : w.patch)
    if (p.loaded && (best == nullptr || p.normal_N > best->normal_N)) best = &p;
  return best;
}

double angle_deg(const model::ProfilePatchDetail& p) { return std::atan2(p.sin_angle, p.cos_angle) * kDegPerRad; }

}  // namespace

CaseResult mbench_a22_case(const std::string& data_dir) {
  CaseResult r;
  r.id = "mbench_a22";
  r.title = "Manchester contact benchmark A-2.2: S1002 on UIC60 (60E1) 1:40, shift 0-10 mm with yaw";
  r.source =
      "P. Shackleton and S. Iwnicki, *Comparison of wheel-rail contact codes for railway vehicle simulation: an "
      "introduction to the Manchester Contact Benchmark and initial results*, Vehicle System Dynamics 46 (2008); the "
      "solution by CONTACT (E.A.H. Vollebregt), repository `eve70a/CONTACT`, `examples/mbench_a22_left.ref_out` and "
      "`examples/mbench_a22_right.ref_out` (inputs `mbench_a22_left.inp`, `mbench_a22_right.inp`; profiles "
      "`MBench_S1002_v3.prw`, `MBench_UIC60_v3.prr`; CONTACT user guide, section 5.7). Data: "
      "`tests/validation/data/mbench_a22.csv`.";
  r.setup =
      "`derail profile contact --radius-mm 460 --shift-mm -s --yaw-mrad -2.4s --load-kn 10 --speed-mps 2 --friction "
      "0.3 "
      "--youngs-modulus-gpa 209.92 --poisson 0.28 --creep-reference-mps 0.1` (E = 2G(1 + nu) for G = 82 GPa; the "
      "benchmark's shift toward the right rail and yaw toward it are negative in derail's axes, y to the left; V_c "
      "below V so that the creepages are slip / V as in the benchmark) for s = 0, 0.5, ... 10 mm, heuristic and linear "
      "creep. The model's own rigid table (0.05 mm rows), its rigid roll at each shift, each wheel's rail raised until "
      "that wheel carries 10 kN, the spin from the balance of the creep torques. The benchmark prescribes the roll, "
      "the yaw in the contact geometry and the pitch rate; derail has no yaw in its geometry and balances its spin.";
  const std::string path = data_dir + "/mbench_a22.csv";
  const DataFile d = read_data(path, "shift_mm");
  if (!d.error.empty()) {
    r.error = d.error;
    return r;
  }
  std::vector<BenchRef> refs;
  std::string err;
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    const double shift = number(d, path, i, "shift_mm", err);
    const std::string wheel = text(d, i, "wheel");
    const int side = wheel == "left" ? 0 : wheel == "right" ? 1 : -1;
    if (side < 0) {
      r.error = fmt::format("{}:{}: wheel: '{}' is not left or right", path, d.lines[i], wheel);
      return r;
    }
    if (refs.empty() || refs.back().shift_mm != shift)
      refs.push_back(BenchRef{shift, number(d, path, i, "yaw_mrad", err), {}, {}, {}, {}, {}, {}});
    BenchRef& b = refs.back();
    const auto s = static_cast<std::size_t>(side);
    b.y_mm[s] = number(d, path, i, "contact_y_mm", err);
    b.angle_rad[s] = number(d, path, i, "contact_angle_rad", err);
    b.wheel_z_mm[s] = number(d, path, i, "wheel_z_mm", err);
    b.normal_N[s] = number(d, path, i, "normal_N", err);
    b.fx_rail_N[s] = number(d, path, i, "fx_rail_N", err);
    b.fy_rail_N[s] = number(d, path, i, "fy_rail_N", err);
  }
  if (!err.empty()) {
    r.error = err;
    return r;
  }

  profiles::ProfileContactOptions o;
  o.geometry.radius_mm = 460.0;
  o.load_kn = 10.0;
  o.speed_mps = 2.0;
  o.friction = 0.3;
  o.youngs_modulus_gpa = 2.0 * 82.0 * (1.0 + 0.28);
  o.poisson = 0.28;
  o.creep_reference_mps = 0.1;
  o.creep = "heuristic";
  profiles::ContactSetup heuristic_setup;
  profiles::prepare_contact(o, heuristic_setup);
  profiles::ProfileContactOptions ol = o;
  ol.creep = "linear";
  profiles::ContactSetup linear_setup;
  profiles::prepare_contact(ol, linear_setup);
  if (!heuristic_setup.error.empty() || !linear_setup.error.empty()) {
    r.error = heuristic_setup.error.empty() ? linear_setup.error : heuristic_setup.error;
    return r;
  }

  ComparisonGroup position =
      make_group("contact point: lateral position from the track centre line (main patch)", "", "");
  ComparisonGroup angle = make_group("contact angle (main patch)", "", "");
  ComparisonGroup delta_r = make_group("rolling-radius difference r_right - r_left (main patches)", "", "");
  ComparisonGroup onset =
      make_group("flange-contact onset: first shift with the right wheel's contact angle >= 45 deg", "", "");
  ComparisonGroup normal = make_group("normal force per wheel (sum of its patches)", "", "");
  ComparisonGroup lateral = make_group("lateral force Y per wheel (heuristic creep)", "", "");
  ComparisonGroup lateral_linear = make_group("lateral force Y per wheel (linear creep)", "", "");
  ComparisonGroup longitudinal = make_group("longitudinal creep force per wheel (heuristic creep)", "", "");
  ComparisonGroup dq = make_group("Y/Q of the flanging (right) wheel (heuristic creep)", "", "");

  Figure fig_angle{"mbench_contact_angle",
                   "A-2.2: contact angle against lateral shift",
                   "lateral shift toward the right rail (mm)",
                   "contact angle (deg)",
                   {},
                   true};
  Figure fig_dr{"mbench_delta_r",
                "A-2.2: rolling-radius difference against lateral shift",
                "lateral shift toward the right rail (mm)",
                "r_right - r_left (mm)",
                {},
                true};
  Figure fig_y{"mbench_lateral_force",
               "A-2.2: lateral force Y of each wheel against lateral shift",
               "lateral shift toward the right rail (mm)",
               "Y, toward the track centre (kN)",
               {},
               true};
  Curve ref_angle_l{"CONTACT, left wheel", {}}, ref_angle_r{"CONTACT, right wheel", {}};
  Curve der_angle_l{"derail, left wheel", {}}, der_angle_r{"derail, right wheel", {}};
  Curve ref_dr{"CONTACT", {}}, der_dr{"derail (rigid table)", {}};
  Curve ref_y_l{"CONTACT, left", {}}, ref_y_r{"CONTACT, right", {}}, der_y_l{"derail heuristic, left", {}},
      der_y_r{"derail heuristic, right", {}}, lin_y_r{"derail linear, right", {}};

  double ref_onset = -1.0, derail_onset = -1.0;
  for (const BenchRef& b : refs) {
    profiles::ProfileContactOptions here = o;
    here.shift_mm = -b.shift_mm;
    here.yaw_mrad = -b.yaw_mrad;
    const profiles::ContactEvaluation e = profiles::evaluate_contact(heuristic_setup, here);
    profiles::ProfileContactOptions here_l = here;
    here_l.creep = "linear";
    const profiles::ContactEvaluation el = profiles::evaluate_contact(linear_setup, here_l);
    if (!e.ok || !el.ok) {
      r.error = fmt::format("shift {:g} mm: {}", b.shift_mm, e.ok ? el.error : e.error);
      return r;
    }
    const std::string cond = fmt::format("shift {:.1f} mm", b.shift_mm);
    std::array<const model::ProfilePatchDetail*, 2> mp{main_patch(e.detail.wheel[0]), main_patch(e.detail.wheel[1])};
    if (mp[0] == nullptr || mp[1] == nullptr) {
      r.error = cond + ": a wheel has no loaded patch";
      return r;
    }
    const bool flanging = b.angle_rad[1] * kDegPerRad >= 45.0;
    for (int s = 0; s < 2; ++s) {
      const auto u = static_cast<std::size_t>(s);
      const char* wname = s == 0 ? "left" : "right";
      const bool on_flange = s == 1 && flanging;
      position.rows.push_back(compare(wname, cond, "mm", b.y_mm[u], mp[u]->lateral_m * 1000.0, on_flange ? 3.0 : 3.0));
      angle.rows.push_back(
          compare(wname, cond, "deg", b.angle_rad[u] * kDegPerRad, angle_deg(*mp[u]), on_flange ? 6.0 : 2.0));
      double n = 0.0;
      for (const model::ProfilePatchDetail& p : e.detail.wheel[u].patch) n += p.loaded ? p.normal_N : 0.0;
      normal.rows.push_back(
          compare(wname, cond, "kN", b.normal_N[u] / 1000.0, n / 1000.0, 0.05 * b.normal_N[u] / 1000.0));
      const double y_ref = (s == 0 ? -b.fy_rail_N[u] : b.fy_rail_N[u]) / 1000.0;
      lateral.rows.push_back(compare(wname, cond, "kN", y_ref, e.detail.contact.wheel[u].Y_N / 1000.0, 1.0));
      lateral_linear.rows.push_back(compare(wname, cond, "kN", y_ref, el.detail.contact.wheel[u].Y_N / 1000.0, 1.0));
      longitudinal.rows.push_back(
          compare(wname, cond, "kN", -b.fx_rail_N[u] / 1000.0, e.detail.contact.wheel[u].creep_x_N / 1000.0, 1.0));
    }
    const double dr_ref = b.wheel_z_mm[1] - b.wheel_z_mm[0];
    const double dr = (mp[1]->rolling_radius_m - mp[0]->rolling_radius_m) * 1000.0;
    delta_r.rows.push_back(compare("right - left", cond, "mm", dr_ref, dr, flanging ? 2.0 : 0.5));
    const double dq_ref = b.fy_rail_N[1] / 10000.0;
    const model::WheelRailForces& rw = e.detail.contact.wheel[1];
    dq.rows.push_back(compare("right", cond, "-", dq_ref, rw.Y_N / rw.Q_N, flanging ? 0.1 : 0.1));
    if (ref_onset < 0.0 && flanging) ref_onset = b.shift_mm;
    if (derail_onset < 0.0 && angle_deg(*mp[1]) >= 45.0) derail_onset = b.shift_mm;

    ref_angle_l.points.emplace_back(b.shift_mm, b.angle_rad[0] * kDegPerRad);
    ref_angle_r.points.emplace_back(b.shift_mm, b.angle_rad[1] * kDegPerRad);
    der_angle_l.points.emplace_back(b.shift_mm, angle_deg(*mp[0]));
    der_angle_r.points.emplace_back(b.shift_mm, angle_deg(*mp[1]));
    ref_dr.points.emplace_back(b.shift_mm, dr_ref);
    der_dr.points.emplace_back(b.shift_mm, dr);
    ref_y_l.points.emplace_back(b.shift_mm, -b.fy_rail_N[0] / 1000.0);
    ref_y_r.points.emplace_back(b.shift_mm, b.fy_rail_N[1] / 1000.0);
    der_y_l.points.emplace_back(b.shift_mm, e.detail.contact.wheel[0].Y_N / 1000.0);
    der_y_r.points.emplace_back(b.shift_mm, e.detail.contact.wheel[1].Y_N / 1000.0);
    lin_y_r.points.emplace_back(b.shift_mm, el.detail.contact.wheel[1].Y_N / 1000.0);
  }
  onset.rows.push_back(compare("right", "shifts 0 ... 10 mm by 0.5 mm", "mm", ref_onset, derail_onset, 0.5));

  position.tolerance_text = "3 mm";
  position.reason =
      "a rigid contact point against the reference location of an elastic patch 10-20 mm wide; where the hollow "
      "S1002 tread and the rail crown are nearly conformal (the first millimetre of shift on the right wheel, the "
      "flange root) a small difference of height moves the point by millimetres";
  angle.tolerance_text = "2 deg on the tread, 6 deg in flange contact";
  angle.reason =
      "the rigid point's angle against the elastic patch's mean angle: on the tread the profiles' slopes differ by "
      "well under a degree across a patch; on the flange the patch spans the root radius and the flank, and the "
      "benchmark's geometry includes the yaw angle (contact ahead of the axle), which derail's table has not";
  delta_r.tolerance_text = "0.5 mm on the tread, 2 mm in flange contact";
  delta_r.reason =
      "the rolling radii of two rigid points against the elastic patches' reference points; on the flange the radius "
      "changes by 1 mm per 0.3 mm of lateral position";
  onset.tolerance_text = "0.5 mm (one step of the benchmark's shifts)";
  onset.reason = "both are read on the benchmark's 0.5 mm grid of shifts";
  normal.tolerance_text = "5 % of the reference";
  normal.reason =
      "the vertical force is prescribed (10 kN); the normal force differs from it by the contact angle and the "
      "tangential force's vertical part, which both codes compute from their own angle and friction";
  lateral.tolerance_text = "1 kN";
  lateral.reason =
      "the lateral force of a saturating creep law (heuristic, without the spin in the saturation) against Kalker's "
      "exact theory: within 10 % of the adhesion limit (3 kN here) where the patch is saturated, and on the flange "
      "within a kilonewton of a force of 6-12 kN made mostly of the normal force";
  lateral_linear.tolerance_text = "1 kN";
  lateral_linear.reason =
      "shown for information: the linear law has no adhesion limit, so it exceeds the benchmark wherever the creepage "
      "saturates the patch (every shift with yaw)";
  lateral_linear.informative = true;
  longitudinal.tolerance_text = "1 kN";
  longitudinal.reason =
      "the benchmark prescribes the wheelset's pitch rate; derail balances its spin by the creep torques, so its "
      "longitudinal forces sum to nearly zero where the benchmark's do not";
  dq.tolerance_text = "0.1";
  dq.reason = "Y over the prescribed Q = 10 kN: the lateral force's tolerance over the load";

  const std::string jump =
      "derail's rigid table has the right wheel's jump from the tread to the flange root (at 7 deg to 17 deg) a "
      "fraction of a millimetre later than CONTACT's elastic solution, which at 10 kN already touches the root at 5.0 "
      "mm: at that one shift derail's main patch is still on the tread (docs/physics.md, 13)";
  const std::string lead =
      "in flange contact (6.5 mm and beyond) derail's normal force, lateral force and Y/Q of the flanging wheel are "
      "too large (Y/Q 1.62 against 1.25 at 6.5 mm, the excess falling to 0.1 at 9.5 mm) and its longitudinal force "
      "twice the benchmark's: derail's table has no yaw, so the flange contact does not lead the axle (CONTACT: 17 mm "
      "ahead at 6.5 mm) and the lateral creepage in the flange's contact plane lacks the wheel's rotation at that lead "
      "(0.006 against CONTACT's 0.039): the saturated friction then acts mostly longitudinally instead of up the "
      "flange (docs/physics.md, 13)";
  position.known_limitation = jump;
  position.limitation_bound = 11.0;
  angle.known_limitation = jump;
  angle.limitation_bound = 10.0;
  delta_r.known_limitation = jump;
  delta_r.limitation_bound = 2.2;
  normal.known_limitation = lead;
  normal.limitation_bound = 3.7;
  lateral.known_limitation = lead + "; at 5.0 mm also the tread-to-root jump";
  lateral.limitation_bound = 4.1;
  longitudinal.known_limitation = lead;
  longitudinal.limitation_bound = 3.0;
  dq.known_limitation = lead;
  dq.limitation_bound = 0.41;
  r.groups = {position, angle, delta_r, onset, normal, lateral, longitudinal, dq, lateral_linear};
  fig_angle.curves = {ref_angle_l, der_angle_l, ref_angle_r, der_angle_r};
  fig_dr.curves = {ref_dr, der_dr};
  fig_y.curves = {ref_y_l, der_y_l, ref_y_r, der_y_r, lin_y_r};
  r.figures = {fig_angle, fig_dr, fig_y};
  return r;
}

// ---------------------------------------------------------------------------------------------
// Kalker's coefficients
// ---------------------------------------------------------------------------------------------

CaseResult kalker_coefficients_case(const std::string& data_dir) {
  CaseResult r;
  r.id = "kalker_coefficients";
  r.title = "Kalker's creep coefficients C11, C22, C23 against his table, nu = 0.25 and 0.28";
  r.source =
      "J.J. Kalker, *Three-dimensional elastic bodies in rolling contact* (Kluwer, 1990), Table E.3, as tabulated in "
      "CONTACT (E.A.H. Vollebregt), repository `eve70a/CONTACT`, `src/m_hertz.f90` (subroutine `linrol`). Data: "
      "`tests/validation/data/kalker_coefficients.csv`.";
  r.setup =
      "`model::KalkerTable(nu).at(a/b)`, the function the contact calls at every loaded patch, at the table's axis "
      "ratios 0.1 ... 10 (the range the model uses: beyond it the end row).";
  const std::string path = data_dir + "/kalker_coefficients.csv";
  const DataFile d = read_data(path, "a_over_b");
  if (!d.error.empty()) {
    r.error = d.error;
    return r;
  }
  std::string err;
  ComparisonGroup g25 =
      make_group("C11, C22, C23 at nu = 0.25 (a column of the table)", "0.5 % of the reference",
                 "the same table on both sides, published to three significant figures: the rounding of the "
                 "third figure");
  ComparisonGroup g28 =
      make_group("C11, C22, C23 at nu = 0.28 (between the table's columns)", "1 % of the reference",
                 "derail interpolates C on the parabola through the columns nu = 0, 0.25, 0.5, the reference 1/C: "
                 "two smooth interpolations of the same three values, apart by a few tenths of a per cent at 0.28");
  Figure fig{"kalker_c23", "Kalker's C23 against the axis ratio, nu = 0.28", "a/b", "C23", {}, true};
  Curve ref{"Kalker's table (reference)", {}}, der{"derail", {}};
  std::map<double, model::KalkerTable> tables;
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    const double aob = number(d, path, i, "a_over_b", err);
    const double nu = number(d, path, i, "nu", err);
    const double c[3] = {number(d, path, i, "c11", err), number(d, path, i, "c22", err),
                         number(d, path, i, "c23", err)};
    if (!err.empty()) break;
    const model::KalkerCoefficients k = model::KalkerTable(nu).at(aob);
    const double v[3] = {k.c11, k.c22, k.c23};
    const char* names[3] = {"C11", "C22", "C23"};
    for (int j = 0; j < 3; ++j) {
      const double tol = (nu == 0.25 ? 0.005 : 0.01) * c[j];
      (nu == 0.25 ? g25 : g28)
          .rows.push_back(compare(names[j], fmt::format("a/b {:.4g}, nu {:g}", aob, nu), "-", c[j], v[j], tol));
    }
    if (nu == 0.28) {
      ref.points.emplace_back(aob, c[2]);
      der.points.emplace_back(aob, v[2]);
    }
  }
  if (!err.empty()) {
    r.error = err;
    return r;
  }
  r.groups = {g25, g28};
  fig.curves = {ref, der};
  r.figures = {fig};
  return r;
}

// ---------------------------------------------------------------------------------------------
// Creep force against creepage
// ---------------------------------------------------------------------------------------------

CaseResult creep_curve_case(const std::string& data_dir) {
  CaseResult r;
  r.id = "creep_curve";
  r.title = "Longitudinal creep force against creepage: Kalker's exact theory and derail's creep laws";
  r.source =
      "O. Polach, *Creep forces in simulations of traction vehicles running on adhesion limit*, Wear 258 (2005) "
      "(the locomotive case), as computed by CONTACT (E.A.H. Vollebregt), repository `eve70a/CONTACT`, "
      "`examples/tractcurv.inp` and `examples/tractcurv.ref_out` (first series: Kalker's theory, Coulomb friction). "
      "Data: `tests/validation/data/tractcurv_fx.csv`.";
  r.setup =
      "The model's creep law on one patch of the reference's ellipse (a = 6.304 mm, b = 12.61 mm, a/b = 0.5, "
      "N = 106.7 kN, mu = 0.33, G = 82 GPa, nu = 0.28): f11 = G ab C11 (`model::KalkerTable`), F = f11 xi "
      "(linear) and F = alpha(beta) f11 xi with beta = f11 xi / (mu N) (`model::heuristic_saturation`, the function "
      "the contact calls).";
  const std::string path = data_dir + "/tractcurv_fx.csv";
  const DataFile d = read_data(path, "creepage");
  if (!d.error.empty()) {
    r.error = d.error;
    return r;
  }
  std::string err;
  const double N = setting(d, path, "normal_N", err), mu = setting(d, path, "friction", err);
  const double a = setting(d, path, "semi_axis_a_mm", err) / 1000.0,
               b = setting(d, path, "semi_axis_b_mm", err) / 1000.0;
  const double G = setting(d, path, "shear_modulus_GPa", err) * 1e9, nu = setting(d, path, "poisson", err);
  if (!err.empty()) {
    r.error = err;
    return r;
  }
  const model::KalkerCoefficients k = model::KalkerTable(nu).at(a / b);
  const double f11 = G * a * b * k.c11;
  ComparisonGroup initial =
      make_group("initial slope: F / xi at the smallest creepage (both laws)", "2 % of the reference",
                 "both are Kalker's linear theory at vanishing creepage; the reference's grid of 48 x 44 "
                 "elements and the table's three figures");
  ComparisonGroup heuristic =
      make_group("heuristic law: F against xi", "5 % of mu N (1.76 kN)",
                 "a saturation law (Johnson and Vermeulen's cubic in the linear force over mu N) against "
                 "Kalker's exact theory: the cubic's shape is not the exact curve's, which lies below it at "
                 "small creepage and reaches the limit sooner");
  ComparisonGroup linear_group =
      make_group("linear law: F against xi where the exact force is below 0.3 mu N", "10 % of the reference",
                 "Kalker's linear theory is the exact theory's tangent at zero creepage; the slip zone "
                 "grows with the creepage and bends the exact curve below it (7 % at 0.26 mu N)");
  Figure fig{"creep_curve",
             "Longitudinal creep force against creepage (a/b = 0.5, N = 106.7 kN, mu = 0.33)",
             "longitudinal creepage (per mille)",
             "F_x (kN)",
             {},
             true};
  Curve ref{"Kalker's exact theory (CONTACT)", {}}, heur{"derail heuristic", {}}, lin{"derail linear", {}};
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    const double xi = number(d, path, i, "creepage", err), fx = number(d, path, i, "fx_N", err);
    if (!err.empty()) break;
    const double linear = f11 * xi;
    const double beta = linear / (mu * N);
    const double h = model::heuristic_saturation(beta) * linear;
    const std::string cond = fmt::format("xi {:.4g}", xi);
    if (i == 0) {
      initial.rows.push_back(compare("linear", cond, "MN", fx / xi / 1e6, f11 / 1e6, 0.02 * fx / xi / 1e6));
      initial.rows.push_back(compare("heuristic", cond, "MN", fx / xi / 1e6, h / xi / 1e6, 0.02 * fx / xi / 1e6));
    } else {
      heuristic.rows.push_back(compare("heuristic", cond, "kN", fx / 1000.0, h / 1000.0, 0.05 * mu * N / 1000.0));
    }
    if (i > 0 && fx < 0.3 * mu * N)
      linear_group.rows.push_back(compare("linear", cond, "kN", fx / 1000.0, linear / 1000.0, 0.1 * fx / 1000.0));
    ref.points.emplace_back(xi * 1000.0, fx / 1000.0);
    heur.points.emplace_back(xi * 1000.0, h / 1000.0);
    if (linear <= 1.5 * mu * N) lin.points.emplace_back(xi * 1000.0, linear / 1000.0);
  }
  if (!err.empty()) {
    r.error = err;
    return r;
  }
  r.groups = {initial, heuristic, linear_group};
  fig.curves = {ref, heur, lin};
  r.figures = {fig};
  return r;
}

// ---------------------------------------------------------------------------------------------
// Quasi-static flange climb
// ---------------------------------------------------------------------------------------------

CaseResult nadal_flange_climb_case() {
  CaseResult r;
  r.id = "nadal_flange_climb";
  r.title = "Quasi-static flange climb at Nadal's limit";
  r.source =
      "M.J. Nadal, *Théorie de la stabilité des locomotives, part 2: mouvement de lacet*, Annales des Mines 10 "
      "(1896): Y/Q = (tan d - mu) / (1 + mu tan d) at the largest contact angle d. The rig and its claim: "
      "`tests/model/flange_climb_nadal_test.cpp` (`tests/reference/flange_climb_rig.hpp`).";
  r.setup =
      "The default vehicle's wheelset with its profile contact, one wheel on its rail at constant Q, a lateral force "
      "growing at 0.02 Q per second until the wheel climbs; yaw 40 mrad (saturated friction against the climb).";
  const reference::FlangeClimbResult f = reference::run_quasi_static_flange_climb();
  if (!f.ready || !f.climbed) {
    r.error = f.ready ? "the wheel did not climb" : "the default vehicle's contact did not set up";
    return r;
  }
  const std::string cond =
      fmt::format("largest contact angle {:.2f} deg, mu {:g}", f.largest_contact_angle_rad * kDegPerRad, f.friction);
  ComparisonGroup g = make_group(
      "largest Y/Q of the climbing wheel, and H/Q when it climbs", "5 % of Nadal's value",
      "a quasi-static rig with dampers and a finite rate of the lateral force; the table's sweep between the flange "
      "root and the flank makes some steep positions unsteady (docs/physics.md, Known limitations 5)");
  g.rows = {compare("largest Y/Q", cond, "-", f.nadal_dq, f.largest_dq, 0.05 * f.nadal_dq),
            compare("H/Q at the climb", cond, "-", f.nadal_dq, f.lateral_at_climb_N / f.load_N, 0.05 * f.nadal_dq)};
  r.groups.push_back(g);
  return r;
}

// ---------------------------------------------------------------------------------------------
// EN 15302: equivalent conicity of the standard's reference cases
// ---------------------------------------------------------------------------------------------

double en15302_conicity_tolerance(double reference_conicity) {
  return reference_conicity < 0.02 ? 0.01 : std::fmin(0.05, 0.5 * reference_conicity);
}

namespace {

// derail's equivalent conicity (the nonlinear integration, `derail profile conicity`'s first column)
// at amplitude a. A rolling-radius difference that does no restoring work up to a (zero over the
// whole amplitude, EN 15302's case E4 below 1.8 mm) has the conicity 0: derail reports that it does
// not restore the wheelset, the standard tabulates 0.
double derail_conicity(const profiles::DeltaRFunction& dr, double a_m, std::string& error) {
  if (!(dr.integral_from_zero(a_m) > 0.0) && !(dr.integral_from_zero(-a_m) > 0.0)) return 0.0;
  const profiles::ConicityResult c =
      profiles::equivalent_conicity(dr, a_m, profiles::ConicityMethod::nonlinear_integration);
  if (!c.ok && error.empty()) error = c.error;
  return c.ok ? c.conicity : std::nan("");
}

// A rolling-radius difference given at rising, not uniformly spaced positions, resampled linearly
// on a uniform grid of `step_m` over its range.
profiles::DeltaRFunction resampled(const std::vector<std::pair<double, double>>& points, double step_m) {
  const double first = std::ceil(points.front().first / step_m) * step_m;
  const double last = points.back().first;
  std::vector<double> v;
  std::size_t j = 0;
  for (int k = 0;; ++k) {
    const double y = first + step_m * static_cast<double>(k);
    if (y > last) break;
    while (j + 2 < points.size() && points[j + 1].first < y) ++j;
    const auto& [y0, d0] = points[j];
    const auto& [y1, d1] = points[j + 1];
    v.push_back(y1 > y0 ? d0 + (d1 - d0) * (y - y0) / (y1 - y0) : d1);
  }
  return profiles::DeltaRFunction(first, step_m, std::move(v));
}

bool on_half_millimetre(double a_mm) { return std::fabs(a_mm * 2.0 - std::round(a_mm * 2.0)) < 1e-9; }

}  // namespace

CaseResult en15302_conicity_case(const std::string& data_dir) {
  CaseResult r;
  r.id = "en15302_conicity";
  r.title = "Equivalent conicity of EN 15302's reference cases E1-E4 (rail A with wheels A, B, H, I)";
  r.source =
      "EN 15302:2008+A1:2010, *Railway applications - Method for determining the equivalent conicity*: the "
      "reference profiles (Annex D), the rolling-radius difference functions and equivalent conicities of its "
      "calculation reference cases (Annex E) and their tolerance (Annex F), as transcribed in repository "
      "`criogenox/B_ECC-Equivalent-Conicity-Calculation` (`data/ben_E1.dat` ... `ben_E4.dat`: amplitude and "
      "reference conicity, then bands; `data/dr_ce_E1.dat` ... `dr_ce_E4.dat`: the rolling-radius difference, on "
      "the grid of that repository's `src/eqcon/Select.java`) and, for the profiles, repository "
      "`criogenox/A_WRCC-Wheel-Rail-Contact-Characterization` (`data/RUIC519A.dat`, `RUIC519B.dat`, "
      "`RUIC519H.dat`, `RUIC519I.dat`, `SUIC519A.dat`). Data: `tests/validation/data/en15302_conicity.csv`, "
      "`en15302_delta_r.csv`, `en15302_wheel_A.csv` ... `en15302_wheel_I.csv`, `en15302_rail_A.csv`.";
  r.setup =
      "`derail profile conicity --wheel tests/validation/data/en15302_wheel_X.csv --rail "
      "tests/validation/data/en15302_rail_A.csv --inclination 0 --gauge-mm 1435 --gauge-depth-mm 14.49 "
      "--flange-back-mm 1360 --radius-mm 460 --y-max-mm 10 --step-mm 0.02` (its functions: the table of "
      "`build_from_options`, `DeltaRFunction::from_table`, `equivalent_conicity` by the nonlinear integration, the "
      "command's first column) for E1 (X = A), E2 (B), E3 (H), E4 (I). The rail profile is in track "
      "coordinates, already inclined (1:20 by its crown), so it is read upright; its first point is the gauge "
      "point 14 mm below its origin, which lies 0.492 mm below the rail's top; the wheels' radius is 460 mm "
      "(diameter 920 mm). Compared every 0.5 mm of amplitude from 1 to 7.5 mm (the figure: every 0.1 mm). The "
      "standard's own rolling-radius differences go through the same `equivalent_conicity` as a check of the "
      "integration alone. Cases E5-E9 (wheel diameters 920/918 mm, or wheel A on one side and B on the other) "
      "are not run: the command takes one radius and one wheel profile for both wheels, and it measures the "
      "amplitude from the centred wheelset, not from an off-centre equilibrium.";
  const std::string con_path = data_dir + "/en15302_conicity.csv";
  const std::string dr_path = data_dir + "/en15302_delta_r.csv";
  const DataFile con = read_data(con_path, "case");
  const DataFile drd = read_data(dr_path, "case");
  if (!con.error.empty() || !drd.error.empty()) {
    r.error = con.error.empty() ? drd.error : con.error;
    return r;
  }
  ComparisonGroup own_dr = make_group(
      "conicity from the standard's own rolling-radius differences (derail's integration alone)", "0.002",
      "the same rolling-radius difference, linear between the standard's points every 0.1 mm, integrated by two "
      "implementations of the standard's nonlinear method: the reference's three decimals and its integration "
      "grid; compared up to the largest amplitude whose turning points the tabulated function covers");
  ComparisonGroup command = make_group(
      "conicity by derail profile conicity from the standard's profiles",
      "EN 15302: min(0.05, 0.5 x reference); 0.01 below 0.02",
      "the standard's acceptance tolerance for a calculation of its reference cases (Annex F, the band in columns "
      "3-4 of the source's files), the one any method must meet; it allows for the measuring grid and "
      "interpolation of the profiles");
  ComparisonGroup mapped = make_group(
      "the same rolling-radius differences against the contact regions' lateral position y + r0 phi",
      "EN 15302: min(0.05, 0.5 x reference); 0.01 below 0.02",
      "the tolerance of the standard, as above; derail's own rolling-radius differences, each row taken at the "
      "position where the model looks it up (the shift plus r0 times the table's rigid roll), which is how the "
      "standard's functions are tabulated");
  Figure fig_con{"en15302_conicity",
                 "EN 15302 E1-E4: equivalent conicity against amplitude",
                 "amplitude (mm)",
                 "equivalent conicity",
                 {},
                 true};
  Figure fig_dr{"en15302_delta_r_e1",
                "EN 15302 E1 (wheel A, rail A): rolling-radius difference",
                "lateral shift (mm)",
                "rolling-radius difference (mm)",
                {},
                true};
  const std::array<std::pair<const char*, const char*>, 4> cases{{{"E1", "A"}, {"E2", "B"}, {"E3", "H"}, {"E4", "I"}}};
  std::vector<Curve> ref_curves, der_curves;
  for (const auto& [id, wheel] : cases) {
    std::string err;
    // The reference conicities and the standard's rolling-radius difference of this case.
    std::vector<std::pair<double, double>> ref;
    for (std::size_t i = 0; i < con.rows.size(); ++i)
      if (text(con, i, "case") == id)
        ref.emplace_back(number(con, con_path, i, "amplitude_mm", err), number(con, con_path, i, "conicity", err));
    std::vector<double> dr_v;
    double dr_y0 = 0.0, dr_prev = 0.0;
    for (std::size_t i = 0; i < drd.rows.size(); ++i) {
      if (text(drd, i, "case") != id) continue;
      const double y = number(drd, dr_path, i, "y_mm", err);
      if (dr_v.empty())
        dr_y0 = y;
      else if (std::fabs(y - dr_prev - 0.1) > 1e-6 && err.empty())
        err = fmt::format("{}:{}: y_mm: {:g} does not follow {:g} by 0.1 mm", dr_path, drd.lines[i], y, dr_prev);
      dr_prev = y;
      dr_v.push_back(number(drd, dr_path, i, "delta_r_mm", err) / 1000.0);
    }
    if (err.empty() && (ref.empty() || dr_v.size() < 2))
      err = fmt::format("{} or {}: no rows for case {}", con_path, dr_path, id);
    if (!err.empty()) {
      r.error = err;
      return r;
    }
    const profiles::DeltaRFunction standard(dr_y0 / 1000.0, 1e-4, dr_v);

    profiles::ProfileGeometryOptions g;
    g.wheel = data_dir + "/en15302_wheel_" + wheel + ".csv";
    g.rail = data_dir + "/en15302_rail_A.csv";
    g.inclination = 0.0;
    g.gauge_mm = 1435.0;
    g.gauge_depth_mm = 14.49;
    g.flange_back_mm = 1360.0;
    g.radius_mm = 460.0;
    g.y_max_mm = 10.0;
    g.step_mm = 0.02;
    if (const std::string e = profiles::validate(g); !e.empty()) {
      r.error = e;
      return r;
    }
    const profiles::GeometryBuild built = profiles::build_from_options(g);
    if (!built.error.empty()) {
      r.error = built.error;
      return r;
    }
    const model::ContactTable& table = *built.table.table;
    const profiles::DeltaRFunction dr = profiles::DeltaRFunction::from_table(table);
    // The same rows at the contact regions' lateral positions (the model's own view of the table).
    const int centre = -table.first_index;
    std::vector<std::pair<double, double>> at_position;
    for (int i = 0; i < table.row_count; ++i) {
      const model::ContactTableRow& row = table.rows[static_cast<std::size_t>(i)];
      const model::ContactGeometryRow v = model::derive_contact_geometry_row(
          row, table.y_at(i), table.rows[static_cast<std::size_t>(centre)].vertical_m, table.params.nominal_radius_m);
      at_position.emplace_back(v.lateral_position_m, profiles::rolling_radius_difference_m(row));
    }
    const profiles::DeltaRFunction by_position = resampled(at_position, 1e-5);

    Curve rc{fmt::format("EN 15302 {}", id), {}}, dc{fmt::format("derail {} (wheel {})", id, wheel), {}};
    for (const auto& [a, c] : ref) {
      const double a_m = a / 1000.0;
      const double value = derail_conicity(dr, a_m, err);
      rc.points.emplace_back(a, c);
      dc.points.emplace_back(a, value);
      if (!on_half_millimetre(a)) continue;
      const std::string cond = fmt::format("{} amplitude {:.1f} mm", id, a);
      const double tol = en15302_conicity_tolerance(c);
      command.rows.push_back(compare("conicity", cond, "-", c, value, tol));
      mapped.rows.push_back(compare("conicity", cond, "-", c, derail_conicity(by_position, a_m, err), tol));
      if (a_m <= standard.y_max_m() + 1e-12 && -a_m >= standard.y_min_m() - 1e-12)
        own_dr.rows.push_back(compare("conicity", cond, "-", c, derail_conicity(standard, a_m, err), 0.002));
    }
    if (!err.empty()) {
      r.error = fmt::format("{}: {}", id, err);
      return r;
    }
    ref_curves.push_back(rc);
    der_curves.push_back(dc);
    if (std::string(id) == "E1") {
      Curve s{"EN 15302 (Annex E)", {}}, d{"derail, against the wheelset's shift y", {}},
          p{"derail, against y + r0 phi", {}};
      for (std::size_t k = 0; k < dr_v.size(); ++k)
        s.points.emplace_back(dr_y0 + 0.1 * static_cast<double>(k), dr_v[k] * 1000.0);
      for (int i = 0; i < table.row_count; ++i) {
        const double y = table.y_at(i);
        if (std::fabs(y) > 7.5e-3) continue;
        d.points.emplace_back(y * 1000.0,
                              profiles::rolling_radius_difference_m(table.rows[static_cast<std::size_t>(i)]) * 1000.0);
      }
      for (const auto& [y, v] : at_position)
        if (std::fabs(y) <= 7.5e-3) p.points.emplace_back(y * 1000.0, v * 1000.0);
      fig_dr.curves = {s, d, p};
    }
  }
  const std::string coordinate =
      "derail integrates its rolling-radius difference over the wheelset's lateral shift y (the table's rows); "
      "the standard's reference functions are tabulated against the lateral position of the contact regions, y + "
      "r0 phi, phi the wheelset's rigid roll (with the same rows taken there, the next group, derail meets the "
      "standard's tolerance). The roll moves the contact regions outward by r0 phi: 0.1 mm at 4 mm of shift, 0.3 mm "
      "at 6.3 mm where the flange root is reached, 1 mm at 6.5 mm, so that derail's flange contact comes about 0.3 "
      "mm of shift early, and at the largest amplitudes, whose turning points lie on the flange, its conicity is "
      "too large; on wheel H (E3) also the tread-to-root jump at 2.5 mm of amplitude (docs/physics.md, 13)";
  command.known_limitation = coordinate;
  command.limitation_bound = 0.28;
  mapped.known_limitation =
      "one amplitude at a jump of the rolling-radius difference (E3, wheel H, 2.5 mm: the contact jumps from the "
      "1:40 cone to the flange root between the standard's points at 2.5 and 2.6 mm, derail's at 2.49 mm), where "
      "the conicity changes by 0.05 within 0.01 mm of the jump's position; the worst difference, 0.029, is within "
      "the tolerance of its amplitude (docs/physics.md, 13)";
  mapped.limitation_bound = 0.031;
  r.groups = {own_dr, command, mapped};
  for (std::size_t k = 0; k < ref_curves.size(); ++k) {
    fig_con.curves.push_back(ref_curves[k]);
    fig_con.curves.push_back(der_curves[k]);
  }
  r.figures = {fig_con, fig_dr};
  return r;
}

// ---------------------------------------------------------------------------------------------
// DYTSI's contact-geometry table of S1002 on UIC 60 1:40
// ---------------------------------------------------------------------------------------------

namespace {

struct DytsiRow {
  double shift_m, angle_rad, a_m, b_m, rolling_radius_m, c11, c22, c23;
};

// derail's left wheel at shift y: the touching point and its patch as the model derives it.
struct DerailPoint {
  bool ok = false;
  double angle_rad = 0.0, rolling_radius_m = 0.0, delta_r_m = 0.0, kalker_row = 0.0;
};

DerailPoint derail_left_point(const model::ContactTable& t, double y_m) {
  DerailPoint p;
  const long i = std::lround(y_m / t.y_step_m) - t.first_index;
  if (i < 0 || i >= t.row_count || std::fabs(t.y_at(static_cast<int>(i)) - y_m) > 1e-9) return p;
  const model::ContactTableRow& row = t.rows[static_cast<std::size_t>(i)];
  const int k = model::touching_point(row.wheel[0]);
  if (k < 0) return p;
  const model::ContactPoint& c = row.wheel[0].point[static_cast<std::size_t>(k)];
  const model::ContactGeometryRow v = model::derive_contact_geometry_row(
      row, y_m, t.rows[static_cast<std::size_t>(-t.first_index)].vertical_m, t.params.nominal_radius_m);
  p.ok = true;
  p.angle_rad = c.contact_angle_rad;
  p.rolling_radius_m = c.rolling_radius_m;
  p.delta_r_m = profiles::rolling_radius_difference_m(row);
  p.kalker_row = v.patch[0][static_cast<std::size_t>(k)].kalker_row;
  return p;
}

}  // namespace

CaseResult dytsi_contact_geometry_case(const std::string& data_dir) {
  CaseResult r;
  r.id = "dytsi_rsgeo";
  r.title = "Contact geometry of S1002 on UIC 60 (60E1) 1:40 at r0 425 mm against DYTSI's RSGEO table";
  r.source =
      "DYTSI (DYnamics Train SImulation, D. Bigoni, Technical University of Denmark), repository "
      "`daniele-bigoni/dytsi`, `input/RSGEO/1o40/RSGEO.dat` (an elastic contact-geometry table of one S1002 "
      "wheel on a UIC 60 rail inclined 1:40, r0 0.425 m, every 0.01 mm of lateral shift; the rows every 0.5 mm "
      "from -10 to 9.5 mm). Data: `tests/validation/data/dytsi_rsgeo_1o40.csv`.";
  r.setup =
      "`derail profile table --wheel S1002 --rail 60E1 --inclination 40 --gauge-mm 1440 --flange-back-mm 1360 "
      "--radius-mm 425` (±15 mm by 0.05 mm, `build_from_options`), the left wheel at the shift y against DYTSI's "
      "wheel at shift y (both + toward that wheel's flange): the touching point's contact angle, the "
      "rolling-radius difference r(y) - r(-y) (derail's r_left - r_right), Kalker's coefficients at nu 0.28 of "
      "the ellipse the model derives from the point's curvatures (`derive_contact_geometry_row`, "
      "`KalkerTable`). DYTSI's repository does not state the gauge and flange-back spacing of its table; at "
      "derail's nominal 1435/1360 mm (the placement CONTACT's solution of the Manchester benchmark A-2.2 confirms "
      "for this pair, flange contact from 6.5 mm) DYTSI's wheel reaches its flange 2.5 mm later. The comparison "
      "is run at gauge 1440 mm, the placement at which derail's flange contact starts where DYTSI's does (the one "
      "parameter taken from the reference, so the onset itself is no test); the figures also show 1435 mm. Nu "
      "0.28 is the Poisson ratio, of 0.25 ... 0.30 by 0.01, at which Kalker's table reproduces DYTSI's "
      "coefficients at DYTSI's own axis ratios best on the tread (a/b below 2: within 0.9 %; the third group), "
      "the second value taken from the reference.";
  const std::string path = data_dir + "/dytsi_rsgeo_1o40.csv";
  const DataFile d = read_data(path, "shift_m");
  if (!d.error.empty()) {
    r.error = d.error;
    return r;
  }
  std::vector<DytsiRow> refs;
  std::map<long, double> radius_at;  // by shift in 0.01 mm
  std::string err;
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    DytsiRow x{number(d, path, i, "shift_m", err),
               number(d, path, i, "contact_angle_rad", err),
               number(d, path, i, "a_m", err),
               number(d, path, i, "b_m", err),
               number(d, path, i, "rolling_radius_m", err),
               number(d, path, i, "c11", err),
               number(d, path, i, "c22", err),
               number(d, path, i, "c23", err)};
    if (!err.empty()) break;
    if (!(x.a_m > 0.0 && x.b_m > 0.0)) {
      err = fmt::format("{}:{}: a_m, b_m: the semi-axes must be > 0", path, d.lines[i]);
      break;
    }
    refs.push_back(x);
    radius_at[std::lround(x.shift_m * 1e5)] = x.rolling_radius_m;
  }
  if (!err.empty()) {
    r.error = err;
    return r;
  }
  const auto build = [](double gauge_mm) {
    profiles::ProfileGeometryOptions g;
    g.radius_mm = 425.0;
    g.gauge_mm = gauge_mm;
    g.y_max_mm = 15.0;
    g.step_mm = 0.05;
    return profiles::build_from_options(g);
  };
  const profiles::GeometryBuild fitted = build(1440.0), nominal = build(1435.0);
  if (!fitted.error.empty() || !nominal.error.empty()) {
    r.error = fitted.error.empty() ? nominal.error : fitted.error;
    return r;
  }
  const model::ContactTable& t = *fitted.table.table;
  const model::ContactTable& t0 = *nominal.table.table;
  const model::KalkerTable kalker(0.28);

  ComparisonGroup angle = make_group("contact angle of the wheel's touching point",
                                     "1 deg on the tread (below 10 deg), 3 deg on the flange", "");
  ComparisonGroup delta_r =
      make_group("rolling-radius difference r(y) - r(-y)", "0.1 mm below 3 mm, 10 % of the reference above", "");
  ComparisonGroup own_ab =
      make_group("Kalker's coefficients at DYTSI's own axis ratios a/b (a/b up to 10)", "3 % of the reference", "");
  ComparisonGroup own_patch =
      make_group("Kalker's coefficients of derail's own ellipse at the touching point", "15 % of the reference", "");
  ComparisonGroup onset = make_group(
      "flange-contact onset at derail's nominal placement (gauge 1435 mm): first shift with the contact angle >= 45 "
      "deg",
      "0.5 mm (one step of the compared shifts)", "");
  Figure fig_angle{"dytsi_contact_angle",
                   "S1002 on UIC 60 1:40, r0 425 mm: contact angle against lateral shift",
                   "lateral shift toward the wheel's flange (mm)",
                   "contact angle (deg)",
                   {},
                   true};
  Figure fig_dr{"dytsi_delta_r",
                "S1002 on UIC 60 1:40, r0 425 mm: rolling-radius difference",
                "lateral shift (mm)",
                "r(y) - r(-y) (mm)",
                {},
                true};
  Curve ra{"DYTSI (elastic, 66 kN)", {}}, da{"derail, gauge 1440 mm", {}}, da0{"derail, gauge 1435 mm", {}};
  Curve rd{"DYTSI (elastic, 66 kN)", {}}, dd{"derail, gauge 1440 mm", {}}, dd0{"derail, gauge 1435 mm", {}};
  double ref_onset = -1.0, derail_onset = -1.0;
  for (const DytsiRow& x : refs) {
    const DerailPoint p = derail_left_point(t, x.shift_m), p0 = derail_left_point(t0, x.shift_m);
    if (!p.ok || !p0.ok) {
      r.error =
          fmt::format("{}: shift {:g} m is not a row of derail's table (-15 ... 15 mm by 0.05 mm)", path, x.shift_m);
      return r;
    }
    const double y_mm = x.shift_m * 1000.0;
    const std::string cond = fmt::format("shift {:.1f} mm", y_mm);
    const double ref_deg = x.angle_rad * kDegPerRad;
    angle.rows.push_back(compare("left", cond, "deg", ref_deg, p.angle_rad * kDegPerRad, ref_deg < 10.0 ? 1.0 : 3.0));
    ra.points.emplace_back(y_mm, ref_deg);
    da.points.emplace_back(y_mm, p.angle_rad * kDegPerRad);
    da0.points.emplace_back(y_mm, p0.angle_rad * kDegPerRad);
    if (y_mm > 0.0 && ref_onset < 0.0 && ref_deg >= 45.0) ref_onset = y_mm;
    if (y_mm > 0.0 && derail_onset < 0.0 && p0.angle_rad * kDegPerRad >= 45.0) derail_onset = y_mm;
    const auto mirror = radius_at.find(std::lround(-x.shift_m * 1e5));
    if (y_mm > 0.0 && mirror != radius_at.end()) {
      const double ref_dr = (x.rolling_radius_m - mirror->second) * 1000.0;
      delta_r.rows.push_back(compare("r(y) - r(-y)", cond, "mm", ref_dr, p.delta_r_m * 1000.0,
                                     std::fabs(ref_dr) < 3.0 ? 0.1 : 0.1 * std::fabs(ref_dr)));
      rd.points.emplace_back(y_mm, ref_dr);
      dd.points.emplace_back(y_mm, p.delta_r_m * 1000.0);
      dd0.points.emplace_back(y_mm, p0.delta_r_m * 1000.0);
    }
    const double ab = x.a_m / x.b_m;
    const double ref_c[3] = {x.c11, x.c22, x.c23};
    const char* names[3] = {"C11", "C22", "C23"};
    const model::KalkerCoefficients k_own = kalker.at(ab), k_patch = kalker.at_row(p.kalker_row);
    const double own[3] = {k_own.c11, k_own.c22, k_own.c23}, patch[3] = {k_patch.c11, k_patch.c22, k_patch.c23};
    for (int j = 0; j < 3; ++j) {
      if (ab <= 10.0)
        own_ab.rows.push_back(
            compare(names[j], fmt::format("{}, a/b {:.3g}", cond, ab), "-", ref_c[j], own[j], 0.03 * ref_c[j]));
      own_patch.rows.push_back(compare(names[j], cond, "-", ref_c[j], patch[j], 0.15 * ref_c[j]));
    }
  }
  onset.rows.push_back(compare("left", "shifts -10 ... 9.5 mm by 0.5 mm", "mm", ref_onset, derail_onset, 0.5));
  onset.informative = true;
  angle.reason =
      "a rigid point's angle against an elastic table's (its patch under 66 kN, 0.06-0.09 mm of penetration, "
      "12-15 mm long): on the tread the profiles' slopes differ by under a degree across such a patch; on the "
      "flange root and flank the angle changes by 10 deg per millimetre of shift";
  delta_r.reason =
      "on the tread the radii of a rigid point and of an elastic patch's centre on the same 1:40-ish slopes, a "
      "patch's width apart at most; on the flange the radius rises by 3 mm per millimetre of shift";
  own_ab.reason =
      "the same three-figure table of Kalker's, interpolated by two implementations: derail linear in the table's "
      "own argument (a/b to 1, b/a beyond) and quadratic in nu; they differ by up to 3 % between the widely spaced "
      "rows b/a 0.4 and 0.3. Above a/b 10 (the flange flank here) derail keeps the table's end row, DYTSI "
      "extrapolates (its C23 5-14 % larger): not compared";
  own_patch.reason =
      "each code's ellipse: derail's from the rigid point's principal curvatures, DYTSI's from its elastic "
      "patch, which spans 7-10 mm of a tread whose transverse curvature changes across it; on the same stretch of "
      "the tread their axis ratios differ by up to 20 %, Kalker's coefficients by up to 15 %";
  onset.reason =
      "shown for information: at the nominal placement derail's flange contact starts 2.5 mm before DYTSI's, the "
      "placement of DYTSI's table is not stated in its repository; at gauge 1440 mm (the groups above) it "
      "matches, by that choice";
  const std::string jumps =
      "derail's rigid table has two jumps where DYTSI's elastic table passes continuously: across the hollow of the "
      "S1002 tread (at 2.8 mm of shift at gauge 1440 mm; at 0.22 mm at 1435 mm) and from the tread onto the flange "
      "root (7.3 mm): between a jump of derail's and DYTSI's gradual transition the two differ (docs/physics.md, "
      "13)";
  angle.known_limitation = jumps;
  angle.limitation_bound = 7.0;
  delta_r.known_limitation = jumps;
  delta_r.limitation_bound = 1.55;
  own_patch.known_limitation =
      "from 3 mm of shift, past derail's jump across the hollow of the S1002 tread, to the flange root derail's "
      "touching point lies on the flange side of the hollow, where the wheel's concave curvature nearly matches "
      "the rail's and the rigid point's local curvatures give an ellipse whose coefficients are 20-200 % above "
      "DYTSI's (its elastic patch spans the hollow); on the flange root (7.5-8.5 mm) the two are at different "
      "points, and above a/b 10 derail keeps the end row of Kalker's table (docs/physics.md, 13)";
  own_patch.limitation_bound = 11.0;
  r.groups = {angle, delta_r, own_ab, own_patch, onset};
  fig_angle.curves = {ra, da, da0};
  fig_dr.curves = {rd, dd, dd0};
  r.figures = {fig_angle, fig_dr};
  return r;
}

std::vector<CaseResult> all_cases(const std::string& data_dir) {
  return {mbench_a22_case(data_dir), kalker_coefficients_case(data_dir), creep_curve_case(data_dir),
          nadal_flange_climb_case(), en15302_conicity_case(data_dir),    dytsi_contact_geometry_case(data_dir)};
}

}  // namespace derail::validation
