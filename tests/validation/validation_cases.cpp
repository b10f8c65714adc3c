#include "validation_cases.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "derail/model/hertz_contact.hpp"
#include "derail/model/heuristic_creep.hpp"
#include "derail/model/kalker_table.hpp"
#include "derail/model/physical_constants.hpp"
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
  if (d.header.empty()) d.error = path + ": no header line starting with '" + first_column + "'";
  else if (d.rows.empty()) d.error = path + ": no data rows";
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
      "`derail profile contact --radius-mm 460 --shift-mm -s --yaw-mrad -2.4s --load-kn 10 --speed-mps 2 --friction 0.3 "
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
    if (refs.empty() || refs.back().shift_mm != shift) refs.push_back(BenchRef{shift, number(d, path, i, "yaw_mrad", err), {}, {}, {}, {}, {}, {}});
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

  ComparisonGroup position = make_group("contact point: lateral position from the track centre line (main patch)", "", "");
  ComparisonGroup angle = make_group("contact angle (main patch)", "", "");
  ComparisonGroup delta_r = make_group("rolling-radius difference r_right - r_left (main patches)", "", "");
  ComparisonGroup onset = make_group("flange-contact onset: first shift with the right wheel's contact angle >= 45 deg", "", "");
  ComparisonGroup normal = make_group("normal force per wheel (sum of its patches)", "", "");
  ComparisonGroup lateral = make_group("lateral force Y per wheel (heuristic creep)", "", "");
  ComparisonGroup lateral_linear = make_group("lateral force Y per wheel (linear creep)", "", "");
  ComparisonGroup longitudinal = make_group("longitudinal creep force per wheel (heuristic creep)", "", "");
  ComparisonGroup dq = make_group("Y/Q of the flanging (right) wheel (heuristic creep)", "", "");

  Figure fig_angle{"mbench_contact_angle", "A-2.2: contact angle against lateral shift", "lateral shift toward the right rail (mm)",
                   "contact angle (deg)", {}, true};
  Figure fig_dr{"mbench_delta_r", "A-2.2: rolling-radius difference against lateral shift",
                "lateral shift toward the right rail (mm)", "r_right - r_left (mm)", {}, true};
  Figure fig_y{"mbench_lateral_force", "A-2.2: lateral force Y of each wheel against lateral shift",
               "lateral shift toward the right rail (mm)", "Y, toward the track centre (kN)", {}, true};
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
      angle.rows.push_back(compare(wname, cond, "deg", b.angle_rad[u] * kDegPerRad, angle_deg(*mp[u]), on_flange ? 6.0 : 2.0));
      double n = 0.0;
      for (const model::ProfilePatchDetail& p : e.detail.wheel[u].patch) n += p.loaded ? p.normal_N : 0.0;
      normal.rows.push_back(compare(wname, cond, "kN", b.normal_N[u] / 1000.0, n / 1000.0, 0.05 * b.normal_N[u] / 1000.0));
      const double y_ref = (s == 0 ? -b.fy_rail_N[u] : b.fy_rail_N[u]) / 1000.0;
      lateral.rows.push_back(compare(wname, cond, "kN", y_ref, e.detail.contact.wheel[u].Y_N / 1000.0, 1.0));
      lateral_linear.rows.push_back(
          compare(wname, cond, "kN", y_ref, el.detail.contact.wheel[u].Y_N / 1000.0, 1.0));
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

  const std::string jump = "derail's rigid table has the right wheel's jump from the tread to the flange root (at 7 deg to 17 deg) a fraction of a millimetre later than CONTACT's elastic solution, which at 10 kN already touches the root at 5.0 mm: at that one shift derail's main patch is still on the tread (docs/physics.md, 13)";
  const std::string lead = "in flange contact (6.5 mm and beyond) derail's normal force, lateral force and Y/Q of the flanging wheel are too large (Y/Q 1.62 against 1.25 at 6.5 mm, the excess falling to 0.1 at 9.5 mm) and its longitudinal force twice the benchmark's: derail's table has no yaw, so the flange contact does not lead the axle (CONTACT: 17 mm ahead at 6.5 mm) and the lateral creepage in the flange's contact plane lacks the wheel's rotation at that lead (0.006 against CONTACT's 0.039): the saturated friction then acts mostly longitudinally instead of up the flange (docs/physics.md, 13)";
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
  ComparisonGroup g25 = make_group("C11, C22, C23 at nu = 0.25 (a column of the table)", "0.5 % of the reference",
                      "the same table on both sides, published to three significant figures: the rounding of the "
                      "third figure");
  ComparisonGroup g28 = make_group("C11, C22, C23 at nu = 0.28 (between the table's columns)", "1 % of the reference",
                      "derail interpolates C on the parabola through the columns nu = 0, 0.25, 0.5, the reference 1/C: "
                      "two smooth interpolations of the same three values, apart by a few tenths of a per cent at 0.28");
  Figure fig{"kalker_c23", "Kalker's C23 against the axis ratio, nu = 0.28", "a/b", "C23", {}, true};
  Curve ref{"Kalker's table (reference)", {}}, der{"derail", {}};
  std::map<double, model::KalkerTable> tables;
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    const double aob = number(d, path, i, "a_over_b", err);
    const double nu = number(d, path, i, "nu", err);
    const double c[3] = {number(d, path, i, "c11", err), number(d, path, i, "c22", err), number(d, path, i, "c23", err)};
    if (!err.empty()) break;
    const model::KalkerCoefficients k = model::KalkerTable(nu).at(aob);
    const double v[3] = {k.c11, k.c22, k.c23};
    const char* names[3] = {"C11", "C22", "C23"};
    for (int j = 0; j < 3; ++j) {
      const double tol = (nu == 0.25 ? 0.005 : 0.01) * c[j];
      (nu == 0.25 ? g25 : g28).rows.push_back(compare(names[j], fmt::format("a/b {:.4g}, nu {:g}", aob, nu), "-", c[j], v[j], tol));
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
  const double a = setting(d, path, "semi_axis_a_mm", err) / 1000.0, b = setting(d, path, "semi_axis_b_mm", err) / 1000.0;
  const double G = setting(d, path, "shear_modulus_GPa", err) * 1e9, nu = setting(d, path, "poisson", err);
  if (!err.empty()) {
    r.error = err;
    return r;
  }
  const model::KalkerCoefficients k = model::KalkerTable(nu).at(a / b);
  const double f11 = G * a * b * k.c11;
  ComparisonGroup initial = make_group("initial slope: F / xi at the smallest creepage (both laws)", "2 % of the reference",
                          "both are Kalker's linear theory at vanishing creepage; the reference's grid of 48 x 44 "
                          "elements and the table's three figures");
  ComparisonGroup heuristic = make_group("heuristic law: F against xi", "5 % of mu N (1.76 kN)",
                            "a saturation law (Johnson and Vermeulen's cubic in the linear force over mu N) against "
                            "Kalker's exact theory: the cubic's shape is not the exact curve's, which lies below it at "
                            "small creepage and reaches the limit sooner");
  ComparisonGroup linear_group = make_group("linear law: F against xi where the exact force is below 0.3 mu N", "10 % of the reference",
                               "Kalker's linear theory is the exact theory's tangent at zero creepage; the slip zone "
                               "grows with the creepage and bends the exact curve below it (7 % at 0.26 mu N)");
  Figure fig{"creep_curve", "Longitudinal creep force against creepage (a/b = 0.5, N = 106.7 kN, mu = 0.33)",
             "longitudinal creepage (per mille)", "F_x (kN)", {}, true};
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
    if (i > 0 && fx < 0.3 * mu * N) linear_group.rows.push_back(compare("linear", cond, "kN", fx / 1000.0, linear / 1000.0, 0.1 * fx / 1000.0));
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
  const std::string cond = fmt::format("largest contact angle {:.2f} deg, mu {:g}", f.largest_contact_angle_rad * kDegPerRad, f.friction);
  ComparisonGroup g = make_group(
      "largest Y/Q of the climbing wheel, and H/Q when it climbs", "5 % of Nadal's value",
      "a quasi-static rig with dampers and a finite rate of the lateral force; the table's sweep between the flange "
      "root and the flank makes some steep positions unsteady (docs/physics.md, open point 5)");
  g.rows = {compare("largest Y/Q", cond, "-", f.nadal_dq, f.largest_dq, 0.05 * f.nadal_dq),
            compare("H/Q at the climb", cond, "-", f.nadal_dq, f.lateral_at_climb_N / f.load_N, 0.05 * f.nadal_dq)};
  r.groups.push_back(g);
  return r;
}

std::vector<CaseResult> all_cases(const std::string& data_dir) {
  return {mbench_a22_case(data_dir), kalker_coefficients_case(data_dir), creep_curve_case(data_dir),
          nadal_flange_climb_case()};
}

}  // namespace derail::validation
