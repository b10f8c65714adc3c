#include "derail/profiles/profile_contact_command.hpp"

#include <fmt/format.h>

#include <cmath>

#include "derail/files/output_file.hpp"
#include "derail/model/hertz_contact.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::profiles {
namespace {

constexpr double kDegPerRad = 180.0 / model::kPi;

bool finite(double v) { return std::isfinite(v); }

// The table's rigid roll and vertical position at y, linear between its rows.
struct RigidState {
  double roll_rad, vertical_m;
};
RigidState rigid_at(const model::ContactTable& t, double y_m) {
  const double u = y_m / t.y_step_m - static_cast<double>(t.first_index);
  int i = static_cast<int>(std::floor(u));
  if (i < 0) i = 0;
  if (i > t.row_count - 2) i = t.row_count - 2;
  const double w = u - static_cast<double>(i);
  const model::ContactTableRow& a = t.rows[static_cast<std::size_t>(i)];
  const model::ContactTableRow& b = t.rows[static_cast<std::size_t>(i + 1)];
  return {a.roll_rad + w * (b.roll_rad - a.roll_rad), a.vertical_m + w * (b.vertical_m - a.vertical_m)};
}

double centre_vertical_m(const model::ContactTable& t) {
  return t.rows[static_cast<std::size_t>(-t.first_index)].vertical_m;
}

}  // namespace

std::string validate(const ProfileContactOptions& o) {
  if (const std::string e = validate(o.geometry); !e.empty()) return e;
  if (!finite(o.shift_mm) || std::fabs(o.shift_mm) >= o.geometry.y_max_mm)
    return fmt::format("--shift-mm: {:g} mm is not inside the table's range (|y| < --y-max-mm {:g} mm)", o.shift_mm,
                       o.geometry.y_max_mm);
  if (!finite(o.yaw_mrad) || std::fabs(o.yaw_mrad) > 100.0)
    return fmt::format("--yaw-mrad: {:g} mrad is outside -100 ... 100 mrad", o.yaw_mrad);
  if (!finite(o.load_kn) || !(o.load_kn > 0.0 && o.load_kn <= 500.0))
    return fmt::format("--load-kn: {:g} kN is not in (0, 500] kN", o.load_kn);
  if (!finite(o.speed_mps) || !(o.speed_mps > 0.0 && o.speed_mps <= 200.0))
    return fmt::format("--speed-mps: {:g} m/s is not in (0, 200] m/s", o.speed_mps);
  if (!finite(o.friction) || !(o.friction >= 0.01 && o.friction <= 0.8))
    return fmt::format("--friction: {:g} is outside 0.01 ... 0.8", o.friction);
  if (o.creep != "linear" && o.creep != "heuristic") return "--creep: '" + o.creep + "' is not linear or heuristic";
  if (!finite(o.youngs_modulus_gpa) || !(o.youngs_modulus_gpa >= 150.0 && o.youngs_modulus_gpa <= 250.0))
    return fmt::format("--youngs-modulus-gpa: {:g} GPa is outside 150 ... 250 GPa", o.youngs_modulus_gpa);
  if (!finite(o.poisson) || !(o.poisson >= 0.2 && o.poisson <= 0.4))
    return fmt::format("--poisson: {:g} is outside 0.2 ... 0.4", o.poisson);
  if (!finite(o.creep_reference_mps) || !(o.creep_reference_mps >= 0.1 && o.creep_reference_mps <= 20.0))
    return fmt::format("--creep-reference-mps: {:g} m/s is outside 0.1 ... 20 m/s", o.creep_reference_mps);
  return "";
}

void prepare_contact(const ProfileContactOptions& o, ContactSetup& s) {
  s.build = build_from_options(o.geometry);
  if (!s.build.error.empty()) {
    s.error = s.build.error;
    return;
  }
  const model::ContactTable& t = *s.build.table.table;
  s.rows.assign(static_cast<std::size_t>(t.row_count), model::ContactGeometryRow{});
  s.geometry = model::derive_contact_geometry(t, 0, s.rows);
  if (s.geometry.row_count == 0) {
    s.error = "the table has no centred row (y = 0)";
    return;
  }
  // The built-in default vehicle's track and model settings, with the options' material, friction
  // and creep law.
  model::VehicleParams p = model::default_high_speed_vehicle();
  p.youngs_modulus_Pa = o.youngs_modulus_gpa * 1e9;
  p.poisson_ratio = o.poisson;
  p.friction_coefficient = o.friction;
  p.creep_law = o.creep == "linear" ? model::CreepLaw::linear : model::CreepLaw::heuristic;
  p.creep_reference_speed_mps = o.creep_reference_mps;
  p.wheel_radius_m = o.geometry.radius_mm / 1000.0;
  s.params = model::ProfileContactParams::from(p, o.load_kn * 1000.0, s.geometry);
}

ContactEvaluation evaluate_contact(const ContactSetup& s, const ProfileContactOptions& o) {
  ContactEvaluation e;
  if (!s.error.empty()) {
    e.error = s.error;
    return e;
  }
  const model::ContactTable& t = *s.build.table.table;
  e.shift_m = o.shift_mm / 1000.0;
  e.yaw_rad = o.yaw_mrad / 1000.0;
  const RigidState rigid = rigid_at(t, e.shift_m);
  e.roll_rad = rigid.roll_rad;
  e.z_m = rigid.vertical_m - centre_vertical_m(t);
  const model::WheelsetMotion m{e.shift_m, e.z_m, e.roll_rad, e.yaw_rad, 0.0, 0.0, 0.0, 0.0};
  const double target_N = o.load_kn * 1000.0;
  model::TrackPoint rail{};
  const auto q_of = [&](const model::TrackPoint& r, int side) {
    const model::WheelsetContact c = model::profile_wheelset_contact(s.params, m, r, o.speed_mps, 0.0);
    return c.wheel[static_cast<std::size_t>(side)].Q_N;
  };
  // Each wheel's rail offset by bisection (Q rises with it), the other held; a few passes, as the
  // wheels couple only weakly (through the spin's balance in the tangential forces' vertical parts).
  for (int pass = 0; pass < 6; ++pass) {
    for (int side = 0; side < model::kSides; ++side) {
      double lo = -0.005, hi = 0.005;
      for (int i = 0; i < 80; ++i) {
        model::TrackPoint trial = rail;
        const double mid = 0.5 * (lo + hi);
        trial.rail_vertical_m[static_cast<std::size_t>(side)] = mid;
        if (q_of(trial, side) < target_N)
          lo = mid;
        else
          hi = mid;
      }
      rail.rail_vertical_m[static_cast<std::size_t>(side)] = 0.5 * (lo + hi);
    }
  }
  e.detail = model::profile_wheelset_contact_detail(s.params, m, rail, o.speed_mps, 0.0);
  e.rail_offset_m = rail.rail_vertical_m;
  for (int side = 0; side < model::kSides; ++side) {
    const double q = e.detail.contact.wheel[static_cast<std::size_t>(side)].Q_N;
    if (!(std::fabs(q - target_N) <= 1e-6 * target_N)) {
      e.error = fmt::format("the {} wheel's load does not reach {:g} kN at this shift (Q = {:g} N)",
                            side == 0 ? "left" : "right", o.load_kn, q);
      return e;
    }
  }
  e.ok = true;
  return e;
}

ContactEvaluation evaluate_contact(const ProfileContactOptions& o) {
  ContactSetup s;
  prepare_contact(o, s);
  return evaluate_contact(s, o);
}

std::string contact_csv_header() {
  return "shift_mm,yaw_mrad,roll_mrad,spin_radps,wheel,Y_N,Q_N,Y_over_Q,patch,loaded,track_y_mm,rolling_radius_mm,"
         "contact_angle_deg,normal_N,semi_axis_a_mm,semi_axis_b_mm,creepage_x,creepage_t,creepage_spin_1pm,fx_N,ft_N,"
         "mn_Nm";
}

std::string contact_csv(const ContactEvaluation& e) {
  std::string s = contact_csv_header() + "\n";
  for (int side = 0; side < model::kSides; ++side) {
    const model::WheelRailForces& w = e.detail.contact.wheel[static_cast<std::size_t>(side)];
    const model::ProfileWheelDetail& wd = e.detail.wheel[static_cast<std::size_t>(side)];
    for (int k = 0; k < model::kContactPointsPerWheel; ++k) {
      const model::ProfilePatchDetail& p = wd.patch[static_cast<std::size_t>(k)];
      if (!p.present) continue;
      const double ab = p.sqrt_ab_m * p.sqrt_ab_m;
      const double a = p.loaded ? std::sqrt(ab * p.a_over_b) : 0.0;
      const double b = p.loaded ? std::sqrt(ab / p.a_over_b) : 0.0;
      s += fmt::format(
          "{:.4f},{:.4f},{:.6f},{:.6f},{},{:.3f},{:.3f},{:.6f},{},{},{:.4f},{:.4f},{:.4f},{:.3f},{:.4f},{:.4f},"
          "{:.6e},{:.6e},{:.6e},{:.3f},{:.3f},{:.4f}\n",
          e.shift_m * 1000.0, e.yaw_rad * 1000.0, e.roll_rad * 1000.0, e.detail.spin_radps,
          side == 0 ? "left" : "right", w.Y_N, w.Q_N, w.lifted ? 0.0 : w.Y_N / w.Q_N, k, p.loaded ? 1 : 0,
          p.lateral_m * 1000.0, p.rolling_radius_m * 1000.0, std::atan2(p.sin_angle, p.cos_angle) * kDegPerRad,
          p.normal_N, a * 1000.0, b * 1000.0, p.creepage_x, p.creepage_t, p.creepage_spin_per_m, p.fx_N, p.ft_N,
          p.mn_Nm);
    }
  }
  return s;
}

int run_profile_contact(const ProfileContactOptions& o, std::FILE* out, std::FILE* err) {
  if (const std::string e = validate(o); !e.empty()) {
    fmt::print(err, "derail profile contact: {}\n", e);
    return 2;
  }
  const ContactEvaluation e = evaluate_contact(o);
  if (!e.ok) {
    fmt::print(err, "derail profile contact: {}\n", e.error);
    return 2;
  }
  std::string text;
  if (!o.csv.empty()) {
    if (const std::string w = files::write_output(o.csv, contact_csv(e), out); !w.empty()) {
      fmt::print(err, "derail profile contact: --csv {}\n", w);
      return 1;
    }
    if (o.csv == "-") return 0;
  }
  text += fmt::format(
      "shift {:g} mm, yaw {:g} mrad, rigid roll {:.4f} mrad, {:g} kN per wheel, {:g} m/s, mu {:g}, {} creep; spin "
      "{:.6f} rad/s\n",
      o.shift_mm, o.yaw_mrad, e.roll_rad * 1000.0, o.load_kn, o.speed_mps, o.friction, o.creep, e.detail.spin_radps);
  for (int side = 0; side < model::kSides; ++side) {
    const model::WheelRailForces& w = e.detail.contact.wheel[static_cast<std::size_t>(side)];
    text += fmt::format("{:5} wheel: Y {:9.1f} N  Q {:9.1f} N  Y/Q {:7.4f}  Fx {:8.1f} N\n",
                        side == 0 ? "left" : "right", w.Y_N, w.Q_N, w.lifted ? 0.0 : w.Y_N / w.Q_N, w.creep_x_N);
    const model::ProfileWheelDetail& wd = e.detail.wheel[static_cast<std::size_t>(side)];
    for (int k = 0; k < model::kContactPointsPerWheel; ++k) {
      const model::ProfilePatchDetail& p = wd.patch[static_cast<std::size_t>(k)];
      if (!p.loaded) continue;
      text += fmt::format(
          "  patch {}: q {:.3f} mm, r {:.3f} mm, angle {:.3f} deg, N {:.1f} N, sqrt(ab) {:.3f} mm, a/b {:.3f}\n", k,
          p.lateral_m * 1000.0, p.rolling_radius_m * 1000.0, std::atan2(p.sin_angle, p.cos_angle) * kDegPerRad,
          p.normal_N, p.sqrt_ab_m * 1000.0, p.a_over_b);
    }
  }
  if (const std::string w = files::write_output("-", text, out); !w.empty()) {
    fmt::print(err, "derail profile contact: {}\n", w);
    return 1;
  }
  return 0;
}

}  // namespace derail::profiles
