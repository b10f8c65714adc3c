#include "derail/tools/report_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "derail/files/atomic_file.hpp"
#include "derail/files/output_file.hpp"
#include "derail/tools/critical_speed_table.hpp"
#include "derail/tools/gnuplot_plot.hpp"
#include "derail/tools/paper_figures.hpp"
#include "derail/tools/progress.hpp"
#include "derail/tools/sweep_command.hpp"

namespace derail::tools {
namespace {

using Series = std::map<double, double>;  // speed -> leading outer wheel's max Y/Q

Series select(const std::vector<SweepResult>& results, const std::string& variant, model::CreepLaw law) {
  Series s;
  for (const auto& r : results) {
    if (r.c.variant == variant && r.c.creep == law && r.resets == 0) s[r.c.speed_kmh] = r.leading_outer_dq_max;
  }
  return s;
}

// How often a exceeds b at the speeds both have; text like "12 of 19 speeds".
std::pair<int, int> count_above(const Series& a, const Series& b) {
  int above = 0, n = 0;
  for (const auto& [v, y] : a) {
    const auto it = b.find(v);
    if (it == b.end()) continue;
    ++n;
    if (y > it->second) ++above;
  }
  return {above, n};
}

std::string trend_text(const Series& s) {
  if (s.size() < 2) return "too few speeds on the rails to judge";
  int rises = 0, steps = 0;
  double prev = s.begin()->second;
  for (auto it = std::next(s.begin()); it != s.end(); ++it) {
    ++steps;
    if (it->second >= prev) ++rises;
    prev = it->second;
  }
  return fmt::format("Y/Q {:.3f} at {:g} km/h, {:.3f} at {:g} km/h; rises in {} of {} speed steps", s.begin()->second,
                     s.begin()->first, s.rbegin()->second, s.rbegin()->first, rises, steps);
}

const char* verdict(int above, int n) { return 2 * above > n ? "agrees" : "does not agree"; }

}  // namespace

int run_report_command(const ReportOptions& o, std::FILE* out, std::FILE* err) {
  // The figures span 150 ... 600 km/h: a step of 1 ... 450 km/h gives 2 ... 451 speeds each.
  if (!(o.step_kmh >= 1.0 && o.step_kmh <= 450.0)) {
    fmt::print(err, "derail report: --step {}: must be in [1, 450] km/h\n", o.step_kmh);
    return 2;
  }
  // Progress lines on standard output, each written and checked (files::write_output): a
  // report whose output cannot be written stops at once, with status 1.
  const auto say = [&](const std::string& line) {
    if (const std::string e = files::write_output("-", line, out); !e.empty()) {
      fmt::print(err, "derail report: {}\n", e);
      return false;
    }
    return true;
  };
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    fmt::print(err, "derail report: --out {}: cannot create: {}\n", o.out_dir, ec.message());
    return 2;
  }
  vehicle_data::VehicleChoice choice = o.vehicle;
  choice.creep = "heuristic";
  choice.contact = "conical";  // the report reproduces the source paper: its cone on a knife-edge
  const vehicle_data::VehicleChoiceResult vehicle = vehicle_data::resolve_vehicle(choice);
  if (!vehicle.ok) {
    fmt::print(err, "derail report: {}\n", vehicle.error);
    return 2;
  }
  int status = 0;
  std::string md = fmt::format(
      "# derail report\n\nVehicle: `{}`. Figure set-ups of the source paper: R = 6000 m, no cant (the paper states "
      "none), 150-600 km/h in steps of {:g} km/h, 5 s transition into the curve, statistics over 5 s after 10 s. "
      "Y/Q is the leading outer wheel's maximum (the paper reports the leading wheel, its equation 42). A case whose "
      "vehicle left the rails (inner wheels lifted until the model reset: overturning) is listed in the CSV and left "
      "out of the comparisons.\n\n",
      o.vehicle.vehicle, o.step_kmh);
  std::map<int, std::vector<SweepResult>> figures;
  for (int n = 5; n <= 9; ++n) {
    FigureSetup f = *paper_figure(n);
    f.plan.step_kmh = o.step_kmh;
    if (!say(fmt::format("derail report: figure {} ...\n", n))) return 1;
    {
      const std::vector<SweepCase> cases = plan_sweep(f.plan, vehicle.params, vehicle.contact_table);
      ProgressReporter progress(err, fmt::format("derail report: figure {}", n), static_cast<long>(cases.size()),
                                progress_wanted(err, o.quiet));
      figures[n] = run_sweep(cases, f.track, o.threads, [&](int done, int) { progress.update(done); });
    }
    const std::string base = fmt::format("{}/figure{}", o.out_dir, n);
    if (const std::string e = files::write_file_atomically(base + ".csv", sweep_csv(figures[n])); !e.empty()) {
      fmt::print(err, "derail report: {}\n", e);
      status = 1;
    }
    const PlotResult p =
        plot_dq_against_speed(base + ".svg", f.title, "Y/Q, leading outer wheel (max)", sweep_series(figures[n]));
    md += fmt::format(
        "## {}\n\nData: [figure{}.csv](figure{}.csv){}\n\n", f.title, n, n,
        p.ok ? fmt::format(" — plot: ![figure {}](figure{}.svg)", n, n) : fmt::format(" — no plot: {}", p.message));
    long overturned = 0;
    for (const auto& r : figures[n]) overturned += r.resets > 0 ? 1 : 0;
    if (overturned > 0)
      md += fmt::format("{} case(s) left the rails (overturning at the highest speeds).\n\n", overturned);
  }

  // Paper conclusion 1: Y/Q rises with speed.
  const auto& f5 = figures[5];
  const Series lin = select(f5, "nominal", model::CreepLaw::linear);
  const Series heu = select(f5, "nominal", model::CreepLaw::heuristic);
  md += "## Against the paper's conclusions\n\n";
  md += fmt::format("1. *Y/Q rises with speed.* Heuristic creep: {}. Linear creep: {}.\n", trend_text(heu),
                    trend_text(lin));
  const auto [nl_above, nl_n] = count_above(heu, lin);
  md += fmt::format(
      "2. *Non-linear creep gives higher Y/Q than linear.* Heuristic above linear at {} of {} speeds: ours {}. "
      "Saturation lowers the creep forces for a given creepage, so the wheelsets run further out and nearer the "
      "flange, "
      "and above about 280 km/h the saturated contact no longer holds a steady curving position: a flange-contact "
      "limit cycle raises the maximum.\n",
      nl_above, nl_n, verdict(nl_above, nl_n));
  const std::map<int, std::string> names{{6, "Csy"}, {7, "Csz"}, {8, "Kpy"}, {9, "Kpz"}};
  int item = 3;
  for (const auto& [n, name] : names) {
    const Series soft = select(figures[n], name + "=soft", model::CreepLaw::heuristic);
    const Series hard = select(figures[n], name + "=hard", model::CreepLaw::heuristic);
    const auto [above, cnt] = count_above(hard, soft);
    if (cnt == 0) {
      md += fmt::format(
          "{}. *Hard {} gives higher Y/Q than soft (figure {}).* Not comparable: at every speed one of "
          "the two variants left the rails.{}\n",
          item++, name, n,
          name == "Kpz" ? " With Kpz = 50 kN/m the vehicle is statically unstable in roll: the weight "
                          "above the primary springs times its CG height over them (about 0.40 MN m/rad) "
                          "equals their roll stiffness (8 x 50 kN/m x 1 m^2 = 0.40 MN m/rad), and it "
                          "falls over on any curve. The paper's model presumably lacks this gravity term."
                        : "");
      continue;
    }
    md += fmt::format(
        "{}. *Hard {} gives higher Y/Q than soft (figure {}).* Hard above soft at {} of {} speeds "
        "(heuristic creep): ours {}.\n",
        item++, name, n, above, cnt, verdict(above, cnt));
  }
  md +=
      "\nWhere we differ, the reasons we see: the paper's vehicle data (Kim, Jung & Seok 2011) and its soft/hard "
      "values for Kpy and Csy are not available to us; its Y/Q is quasi-static in a steady curve, ours the maximum "
      "over a window of a dynamic run; and its cant is not stated.\n\n";

  if (!say("derail report: critical speeds ...\n")) return 1;
  const CriticalSpeedSearch search;
  std::vector<CriticalSpeedRow> rows;
  {
    ProgressReporter progress(err, "derail report: critical speeds", kCriticalSpeedJobs, progress_wanted(err, o.quiet));
    rows = critical_speed_table(vehicle.params, search, o.threads, vehicle.contact_table, [&] { progress.step(); });
  }
  if (const std::string e = files::write_file_atomically(o.out_dir + "/critical_speeds.csv", critical_speed_csv(rows));
      !e.empty()) {
    fmt::print(err, "derail report: {}\n", e);
    status = 1;
  }
  md += "## Critical hunting speeds\n\nData: [critical_speeds.csv](critical_speeds.csv)\n\n```\n" +
        critical_speed_text(rows, search) + "```\n";
  if (const std::string e = files::write_file_atomically(o.out_dir + "/README.md", md); !e.empty()) {
    fmt::print(err, "derail report: {}\n", e);
    status = 1;
  }
  if (!say(fmt::format("derail report: wrote {}/README.md\n", o.out_dir))) return 1;
  return status;
}

}  // namespace derail::tools
