#include "derail/tools/sweep_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "derail/files/output_file.hpp"
#include "derail/model/wheel_index.hpp"
#include "derail/tools/paper_figures.hpp"
#include "derail/tools/progress.hpp"
#include "derail/tools/run_choice.hpp"

namespace derail::tools {

std::vector<PlotSeries> sweep_series(const std::vector<SweepResult>& results) {
  std::vector<PlotSeries> series;
  std::map<std::string, std::size_t> index;
  for (const SweepResult& r : results) {
    const std::string name =
        fmt::format("{}, {} creep", r.c.variant, r.c.creep == model::CreepLaw::linear ? "linear" : "heuristic");
    auto [it, inserted] = index.try_emplace(name, series.size());
    if (inserted) series.push_back({name, {}});
    series[it->second].points.emplace_back(r.c.speed_kmh, r.leading_outer_dq_max);
  }
  return series;
}

int run_sweep_command(const SweepOptions& opts, std::FILE* out, std::FILE* err) {
  SweepOptions o = opts;
  std::string title =
      fmt::format("Y/Q of the leading outer wheel, R = {:g} m, cant {:g} mm", o.track.radius_m, o.track.cant_mm);
  if (o.figure) {
    const auto f = paper_figure(*o.figure);
    if (!f) {
      fmt::print(err, "derail sweep: --figure {}: the paper's speed figures are 5, 6, 7, 8 and 9\n", *o.figure);
      return 2;
    }
    o.plan = f->plan;
    o.track = f->track;
    title = f->title;
  }
  if (!(o.plan.step_kmh > 0.0) || !(o.plan.from_kmh >= 0.0) || !(o.plan.to_kmh >= o.plan.from_kmh) ||
      !(o.plan.to_kmh <= 700.0)) {
    fmt::print(err, "derail sweep: --from/--to/--step: need 0 <= from <= to <= 700 and step > 0\n");
    return 2;
  }
  // A bounded table: each speed is a run of every variant and creep law.
  constexpr double kMaxSpeeds = 1001.0;
  if (const double speeds = std::floor((o.plan.to_kmh - o.plan.from_kmh) / o.plan.step_kmh + 1e-9) + 1.0;
      !(speeds <= kMaxSpeeds)) {
    fmt::print(err, "derail sweep: --step {:g}: {:g} speeds from {:g} to {:g} km/h, more than {:g} (widen the step)\n",
               o.plan.step_kmh, speeds, o.plan.from_kmh, o.plan.to_kmh, kMaxSpeeds);
    return 2;
  }
  if (!std::isfinite(o.track.radius_m) || (o.track.radius_m != 0.0 && std::fabs(o.track.radius_m) < 100.0)) {
    fmt::print(err, "derail sweep: --radius-m {}: |R| must be at least 100 m (0 for straight track)\n",
               o.track.radius_m);
    return 2;
  }
  if (!(o.track.cant_mm >= 0.0 && o.track.cant_mm <= 200.0)) {
    fmt::print(err, "derail sweep: --cant-mm {}: must be in [0, 200]\n", o.track.cant_mm);
    return 2;
  }
  // Each case runs settle + window simulated seconds: at most an hour, as simulate's --seconds.
  constexpr double kMaxRun_s = 3600.0;
  if (!(o.track.settle_s > o.track.transition_s) || !(o.track.window_s > 0.0) ||
      !(o.track.settle_s + o.track.window_s <= kMaxRun_s)) {
    fmt::print(err,
               "derail sweep: --settle-s must exceed the {:g} s transition, --window-s be > 0, and the two together "
               "at most {:g} s\n",
               o.track.transition_s, kMaxRun_s);
    return 2;
  }
  if (o.plan.creep != "linear" && o.plan.creep != "heuristic" && o.plan.creep != "both") {
    fmt::print(err, "derail sweep: --creep '{}': expected linear, heuristic or both\n", o.plan.creep);
    return 2;
  }
  vehicle_data::VehicleChoice choice = o.vehicle;
  choice.creep = "heuristic";  // the plan decides the law per case
  const RunChoiceResult resolved = resolve_run_choice(choice, o.irregularity, "sweep", err);
  if (!resolved.ok) return 2;
  const vehicle_data::VehicleChoiceResult& vehicle = resolved.vehicle;
  const IrregularityChoiceResult& irregularity = resolved.irregularity;
  o.track.irregularity = irregularity.track.get();
  if (irregularity.track) title += fmt::format(", irregularity {} (seed {})", o.irregularity.name, o.irregularity.seed);
  const std::vector<SweepCase> cases = plan_sweep(o.plan, vehicle.params, vehicle.contact_table);
  std::vector<SweepResult> results;
  {
    ProgressReporter progress(err, "derail sweep", static_cast<long>(cases.size()), progress_wanted(err, !o.progress));
    results = run_sweep(cases, o.track, o.threads, [&](int done, int) { progress.update(done); });
  }

  // With --csv - standard output carries the CSV alone; the table goes to standard error.
  std::FILE* table = o.csv == "-" ? err : out;
  fmt::print(table, "{}\n", title);
  fmt::print(table, "{:>9}  {:<10} {:<9}  {:>8}  {:>8}  {:>7} {:<5} {:>9}  {:>9} {:<5} {:>7} {:>6}\n", "speed",
             "variant", "creep", "Y/Q max", "Y/Q rms", "all max", "wheel", "SumY kN", "unloading", "wheel", "flange",
             "lift");
  for (const SweepResult& r : results) {
    if (!r.valid()) {
      // A case whose model reset: marked, and none of its numbers shown as a result.
      fmt::print(table, "{:>5g} km/h  {:<10} {:<9}  model reset at t = {:.3f} s: the run is invalid (left the rails)\n",
                 r.c.speed_kmh, r.c.variant, r.c.creep == model::CreepLaw::linear ? "linear" : "heuristic",
                 r.model_reset_at_s);
      continue;
    }
    fmt::print(table,
               "{:>5g} km/h  {:<10} {:<9}  {:8.4f}  {:8.4f}  {:7.4f} {:<5} {:9.2f}  {:9.3f} {:<5} {:6.0f}% {:5.0f}%\n",
               r.c.speed_kmh, r.c.variant, r.c.creep == model::CreepLaw::linear ? "linear" : "heuristic",
               r.leading_outer_dq_max, r.leading_outer_dq_rms, r.dq_max,
               r.dq_max_wheel >= 0 ? model::wheel_name(r.dq_max_wheel) : "none", r.sum_y_max_N / 1e3, r.unloading_max,
               r.unloading_max_wheel >= 0 ? model::wheel_name(r.unloading_max_wheel) : "none", 100.0 * r.flange_share,
               100.0 * r.lift_share);
  }
  int status = 0;
  if (!o.csv.empty()) {
    if (const std::string e = files::write_output(o.csv, sweep_csv(results), out); !e.empty()) {
      fmt::print(err, "derail sweep: --csv {}\n", e);
      status = 1;
    }
  }
  if (!o.plot.empty()) {
    const PlotResult p = plot_dq_against_speed(o.plot, title, "Y/Q, leading outer wheel (max)", sweep_series(results));
    if (!p.ok) {
      fmt::print(err, "derail sweep: {}\n", p.message);
      status = 1;
    }
  }
  return status;
}

}  // namespace derail::tools
