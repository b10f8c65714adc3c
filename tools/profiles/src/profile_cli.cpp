// `table`, `conicity` and `contact`: option parsing only; the work is in profile_commands.cpp and
// profile_contact_command.cpp.
#include "derail/profiles/profile_cli.hpp"

#include <CLI/CLI.hpp>

#include <memory>

#include "derail/profiles/profile_commands.hpp"
#include "derail/profiles/profile_contact_command.hpp"

namespace derail::profiles {
namespace {

void add_geometry_options(CLI::App* c, ProfileGeometryOptions& g) {
  c->add_option("--wheel", g.wheel, "Wheel profile: S1002 or a measured FILE.csv (y_mm,z_mm)")->capture_default_str();
  c->add_option("--rail", g.rail, "Rail profile: 60E1 or a measured FILE.csv (y_mm,z_mm)")->capture_default_str();
  c->add_option("--inclination", g.inclination, "Rail inclination 1:N toward the track centre (0: upright)")
      ->capture_default_str();
  c->add_option("--gauge-mm", g.gauge_mm, "Track gauge in mm")->capture_default_str();
  c->add_option("--gauge-depth-mm", g.gauge_depth_mm, "Gauge measured this far below the top of the rail, mm")
      ->capture_default_str();
  c->add_option("--flange-back-mm", g.flange_back_mm, "Flange-back spacing of the wheelset in mm")
      ->capture_default_str();
  c->add_option("--radius-mm", g.radius_mm, "Nominal rolling radius in mm")->capture_default_str();
  c->add_option("--y-max-mm", g.y_max_mm, "Table rows from -y_max to +y_max, mm")->capture_default_str();
  c->add_option("--step-mm", g.step_mm, "Table grid step in mm")->capture_default_str();
  c->add_option("--two-point-gap-mm", g.two_point_gap_mm, "Second contact point reported up to this gap, mm")
      ->capture_default_str();
}

}  // namespace

void add_profile_commands(CLI::App& app, int& exit_status) {
  auto table = std::make_shared<ProfileTableOptions>();
  CLI::App* t = app.add_subcommand("table", "Contact geometry of a wheelset on its track against the lateral shift");
  add_geometry_options(t, table->geometry);
  t->add_option("--csv", table->csv, "Write the table as CSV to FILE, or - for standard output");
  t->add_option("--out", table->out, "Write the model's binary table to FILE.table");
  t->callback([table, &exit_status] { exit_status = run_profile_table(*table, stdout, stderr); });

  auto conicity = std::make_shared<ProfileConicityOptions>();
  CLI::App* c = app.add_subcommand("conicity", "Equivalent conicity (EN 15302) at amplitudes 1-6 mm");
  add_geometry_options(c, conicity->geometry);
  c->add_option("--amplitude-mm", conicity->amplitudes_mm, "Amplitude in mm (repeatable; default 1 ... 6)");
  c->callback([conicity, &exit_status] { exit_status = run_profile_conicity(*conicity, stdout, stderr); });

  auto contact = std::make_shared<ProfileContactOptions>();
  CLI::App* k = app.add_subcommand(
      "contact",
      "One wheelset at a prescribed shift, yaw, load, speed and friction: the model's contact per wheel and patch");
  add_geometry_options(k, contact->geometry);
  k->add_option("--shift-mm", contact->shift_mm, "Lateral shift of the wheelset on its track, mm (+ to the left)")
      ->capture_default_str();
  k->add_option("--yaw-mrad", contact->yaw_mrad, "Yaw angle of the wheelset, mrad (+ turns left)")
      ->capture_default_str();
  k->add_option("--load-kn", contact->load_kn, "Vertical load of each wheel, kN")->capture_default_str();
  k->add_option("--speed-mps", contact->speed_mps, "Rolling speed, m/s")->capture_default_str();
  k->add_option("--friction", contact->friction, "Coefficient of friction")->capture_default_str();
  k->add_option("--creep", contact->creep, "Creep law: heuristic (saturated) or linear")->capture_default_str();
  k->add_option("--youngs-modulus-gpa", contact->youngs_modulus_gpa, "Young's modulus of wheel and rail, GPa")
      ->capture_default_str();
  k->add_option("--poisson", contact->poisson, "Poisson's ratio of wheel and rail")->capture_default_str();
  k->add_option("--creep-reference-mps", contact->creep_reference_mps,
                "Creepages are slip velocities over max(V, this), m/s (the model's low-speed regularisation)")
      ->capture_default_str();
  k->add_option("--csv", contact->csv, "Write one row per wheel and patch as CSV to FILE, or - for standard output");
  k->callback([contact, &exit_status] { exit_status = run_profile_contact(*contact, stdout, stderr); });
}

}  // namespace derail::profiles
