#include "derail/tools/speed_sweep.hpp"

#include "derail/tools/irregularity_choice.hpp"
#include "derail/tools/parallel_for.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>

#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"

namespace derail::tools {

SweepResult run_sweep_case(const SweepCase& c, const TrackCase& track) {
  model::VehicleParams p = c.params;
  p.creep_law = c.creep;
  model::Vehicle v(p, c.contact_table);
  const double V = model::kmh_to_mps(c.speed_kmh);
  const double kappa = track.radius_m == 0.0 ? 0.0 : 1.0 / track.radius_m;
  const double cant = track.radius_m == 0.0 ? 0.0 : model::cant_angle_rad(track.cant_mm * 1e-3, kappa);
  // Leading outer wheel: the right wheel of wheelset 1 on a left-hand curve, the left on a right-hand one.
  const int outer = kappa < 0.0 ? model::wheel_index(0, 0) : model::wheel_index(0, 1);

  const auto transition_ticks = static_cast<long>(std::llround(track.transition_s / model::Vehicle::kTick_s));
  const auto settle_ticks = static_cast<long>(std::llround(track.settle_s / model::Vehicle::kTick_s));
  const auto window_ticks = static_cast<long>(std::llround(track.window_s / model::Vehicle::kTick_s));
  SweepResult r;
  r.c = c;
  double sum_sq = 0.0;
  long on_rail = 0, flange = 0, lift = 0;
  bool first = true;
  for (long k = 0; k < settle_ticks + window_ticks; ++k) {
    const bool ramping = k < transition_ticks;
    const double ramp = ramping ? static_cast<double>(k) / static_cast<double>(transition_ticks) : 1.0;
    // Through the transition the curve terms change at a constant rate; the dampers see it.
    const double rate = ramping ? 1.0 / track.transition_s : 0.0;
    model::TrackInput in = model::TrackInput::uniform(V, ramp * kappa, ramp * cant, rate * kappa, rate * cant);
    if (track.irregularity != nullptr)
      derail::track::apply_irregularity(*track.irregularity, v.dynamics().topology(), V * v.time_s(), V, in);
    const model::TickOutput& out = v.step(in);
    if (out.status & model::kStatusModelReset) {
      // The vehicle left the rails (or the model its validity): the case is invalid and stops here,
      // it does not go on from rest as if nothing had happened.
      r.model_reset_at_s = v.time_s();
      break;
    }
    if (k < settle_ticks) continue;
    const auto& w = out.wheel[static_cast<unsigned>(outer)];
    if (!w.lifted) {
      if (on_rail == 0 || w.dq > r.leading_outer_dq_max) r.leading_outer_dq_max = w.dq;
      sum_sq += w.dq * w.dq;
      ++on_rail;
    }
    if (out.dq_max_wheel >= 0 && (first || out.dq_max > r.dq_max)) {
      r.dq_max = out.dq_max;
      r.dq_max_wheel = out.dq_max_wheel;
      first = false;
    }
    for (double f : out.sum_y_N) r.sum_y_max_N = std::fmax(r.sum_y_max_N, std::fabs(f));
    if (r.unloading_max_wheel < 0 || out.unloading_max > r.unloading_max) {
      r.unloading_max = out.unloading_max;
      r.unloading_max_wheel = out.unloading_max_wheel;
    }
    if (out.status & model::kStatusFlangeContact) ++flange;
    if (out.status & model::kStatusWheelLift) ++lift;
  }
  r.leading_outer_dq_rms = on_rail > 0 ? std::sqrt(sum_sq / static_cast<double>(on_rail)) : 0.0;
  r.flange_share = static_cast<double>(flange) / static_cast<double>(window_ticks);
  r.lift_share = static_cast<double>(lift) / static_cast<double>(window_ticks);
  r.resets = v.resets();
  return r;
}

std::vector<SweepResult> run_sweep(const std::vector<SweepCase>& cases, const TrackCase& track, int threads,
                                   const std::function<void(int, int)>& progress) {
  std::vector<SweepResult> results(cases.size());
  const int n = static_cast<int>(cases.size());
  std::atomic<int> done{0};
  parallel_for(n, threads, [&](int i) {
    results[static_cast<std::size_t>(i)] = run_sweep_case(cases[static_cast<std::size_t>(i)], track);
    const int d = done.fetch_add(1) + 1;
    if (progress) progress(d, n);  // called from worker threads: the callback must be thread-safe
  });
  return results;
}

std::vector<SweepCase> plan_sweep(const SweepPlan& plan, const model::VehicleParams& base,
                                  const model::ContactGeometry* contact_table) {
  std::vector<SweepCase> cases;
  std::vector<std::pair<std::string, model::VehicleParams>> variants;
  if (plan.vary) {
    for (auto s : {model::Stiffness::soft, model::Stiffness::hard}) {
      model::VehicleParams p = base;
      model::apply_variant(p, *plan.vary, s);
      variants.emplace_back(fmt::format("{}={}", model::to_string(*plan.vary), model::to_string(s)), p);
    }
  } else {
    variants.emplace_back("nominal", base);
  }
  std::vector<model::CreepLaw> laws;
  if (plan.creep == "linear" || plan.creep == "both") laws.push_back(model::CreepLaw::linear);
  if (plan.creep == "heuristic" || plan.creep == "both") laws.push_back(model::CreepLaw::heuristic);
  const int steps = static_cast<int>(std::floor((plan.to_kmh - plan.from_kmh) / plan.step_kmh + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    const double v = plan.from_kmh + i * plan.step_kmh;
    for (const auto& [name, p] : variants) {
      for (auto law : laws) cases.push_back({v, name, law, p, contact_table});
    }
  }
  return cases;
}

std::string sweep_csv(const std::vector<SweepResult>& results) {
  std::string out =
      "speed_kmh,variant,creep,leading_outer_dq_max,leading_outer_dq_rms,dq_max,dq_max_wheel,sum_y_max_kN,"
      "unloading_max,unloading_max_wheel,flange_contact_share,wheel_lift_share,model_resets,model_reset_at_s\n";
  for (const SweepResult& r : results) {
    out += fmt::format(
        "{:g},{},{},{:.6f},{:.6f},{:.6f},{},{:.4f},{:.6f},{},{:.4f},{:.4f},{},{}\n", r.c.speed_kmh, r.c.variant,
        r.c.creep == model::CreepLaw::linear ? "linear" : "heuristic", r.leading_outer_dq_max, r.leading_outer_dq_rms,
        r.dq_max, r.dq_max_wheel >= 0 ? model::wheel_name(r.dq_max_wheel) : "none", r.sum_y_max_N / 1e3,
        r.unloading_max, r.unloading_max_wheel >= 0 ? model::wheel_name(r.unloading_max_wheel) : "none", r.flange_share,
        r.lift_share, r.resets, r.valid() ? std::string("none") : fmt::format("{:.3f}", r.model_reset_at_s));
  }
  return out;
}

}  // namespace derail::tools
