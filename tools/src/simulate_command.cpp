#include "derail/tools/simulate_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "derail/files/output_file.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/tools/run_choice.hpp"
#include "derail/tools/run_statistics.hpp"

namespace derail::tools {
namespace {

using model::kWheels;
using model::kWheelsets;

void append_row(std::string& csv, double t_s, double speed_mps, const model::Vehicle& v) {
  const model::TickOutput& out = v.output();
  fmt::format_to(std::back_inserter(csv), "{:.3f},{:.9g}", t_s, speed_mps);
  for (int i = 0; i < kWheels; ++i) {
    const auto& w = out.wheel[static_cast<unsigned>(i)];
    if (w.lifted)
      fmt::format_to(std::back_inserter(csv), ",{:.9g},{:.9g},lift", w.Y_N, w.Q_N);
    else
      fmt::format_to(std::back_inserter(csv), ",{:.9g},{:.9g},{:.9g}", w.Y_N, w.Q_N, w.dq);
  }
  for (int i = 0; i < kWheelsets; ++i) {
    const auto b = model::VehicleState::wheelset(i);
    fmt::format_to(std::back_inserter(csv), ",{:.9g},{:.9g}", v.state().pos(b, model::Dof::y),
                   v.state().pos(b, model::Dof::yaw));
  }
  char status[96];
  model::status_to_chars(out.status, status, static_cast<int>(sizeof status));
  fmt::format_to(std::back_inserter(csv), ",{:.9g},{},{}\n", out.dq_max,
                 out.dq_max_wheel >= 0 ? model::wheel_name(out.dq_max_wheel) : "none", status);
}

struct SteadyWindow {
  double from_s = 0.0;
  long long ticks = 0;
  std::array<double, kWheels> y_sum{}, q_sum{}, dq_sum{};
  void add(const model::TickOutput& out) {
    ++ticks;
    for (unsigned i = 0; i < static_cast<unsigned>(kWheels); ++i) {
      y_sum[i] += out.wheel[i].Y_N;
      q_sum[i] += out.wheel[i].Q_N;
      dq_sum[i] += out.wheel[i].lifted ? 0.0 : out.wheel[i].dq;
    }
  }
};

std::string curve_text(const SimulateOptions& o) {
  if (!o.radius_m) return "straight track";
  return fmt::format("{} curve R = {:g} m, cant {:g} mm", *o.radius_m > 0 ? "left-hand" : "right-hand",
                     std::fabs(*o.radius_m), o.cant_mm);
}

// A run whose model reset (the state left the rails or the model its validity) proves nothing
// about the curve: its Y/Q, unloading and forces are not a result.
std::string invalid_run_text(double reset_at_s) {
  return fmt::format(
      "model reset at t = {:.3f} s: the run is invalid (the vehicle left the rails or the model its "
      "validity: its Y/Q, unloading and forces are no result)",
      reset_at_s);
}

void print_summary(std::FILE* out, const SimulateOptions& o, const model::Vehicle& v, const RunStatistics& st,
                   const SteadyWindow& steady, double curvature, double cant_rad, double reset_at_s) {
  const double V = model::kmh_to_mps(o.speed_kmh);
  const auto& p = v.dynamics().params();
  fmt::print(out, "derail simulate: {} vehicle, {} creep, {} contact, {:g} km/h, {}, {:g} s ({} ticks of 5 ms)\n",
             o.vehicle.vehicle, p.creep_law == model::CreepLaw::linear ? "linear" : "heuristic",
             p.contact_model == model::ContactModel::conical ? "conical" : "profile", o.speed_kmh, curve_text(o),
             o.seconds, st.ticks);
  if (!o.irregularity.name.empty()) {
    fmt::print(out, "track irregularity: {} (seed {}), ramped in over the first {:g} m\n", o.irregularity.name,
               o.irregularity.seed, o.irregularity.lead_in_m);
  }
  if (curvature != 0.0) {
    const double unbalanced =
        V * V * std::fabs(curvature) * std::cos(cant_rad) - model::kGravity_mps2 * std::sin(std::fabs(cant_rad));
    const double balance_kmh =
        model::mps_to_kmh(std::sqrt(model::kGravity_mps2 * std::tan(std::fabs(cant_rad)) / std::fabs(curvature)));
    fmt::print(out, "unbalanced lateral acceleration {:.3f} m/s2 (balance speed {:.0f} km/h)\n", unbalanced,
               balance_kmh);
  }
  if (reset_at_s >= 0.0) {
    fmt::print(out, "\n{}\n", invalid_run_text(reset_at_s));
    fmt::print(out, "model status: {} resets, {} ticks outside the proven envelope\n", st.reset_ticks,
               st.outside_envelope_ticks);
    return;
  }
  fmt::print(out, "static wheel load Q0 = {:.2f} kN; steady values are means over t >= {:.2f} s\n\n",
             v.dynamics().static_wheel_load_N() / 1e3, steady.from_s);
  fmt::print(out,
             "wheel  Y/Q max  Y/Q 2m max  Y/Q rms  Y/Q steady  Y steady kN  Q steady kN  unloading max  flange %  "
             "lift %\n");
  const double n = static_cast<double>(steady.ticks > 0 ? steady.ticks : 1);
  int worst = -1;
  for (int i = 0; i < kWheels; ++i) {
    const auto& w = st.wheel[static_cast<unsigned>(i)];
    const unsigned u = static_cast<unsigned>(i);
    fmt::print(out, "{:>5}  {:7.4f}  {:10.4f}  {:7.4f}  {:10.4f}  {:11.2f}  {:11.2f}  {:13.3f}  {:8.1f}  {:6.1f}\n",
               model::wheel_name(i), w.dq_max, w.dq_2m_max, w.dq_rms(), steady.dq_sum[u] / n, steady.y_sum[u] / n / 1e3,
               steady.q_sum[u] / n / 1e3, w.unloading_max,
               100.0 * static_cast<double>(w.flange_ticks) / static_cast<double>(st.ticks),
               100.0 * static_cast<double>(w.lift_ticks) / static_cast<double>(st.ticks));
    if (w.dq_samples > 0 && (worst < 0 || w.dq_max > st.wheel[static_cast<unsigned>(worst)].dq_max)) worst = i;
  }
  fmt::print(out, "\n");
  if (worst >= 0) {
    const double dq = st.wheel[static_cast<unsigned>(worst)].dq_max;
    fmt::print(out, "worst Y/Q: {:.4f} on wheel {} ({} the 0.8 flange-climb limit)\n", dq, model::wheel_name(worst),
               dq >= 0.8 ? "AT OR ABOVE" : "below");
  }
  int worst_2m = -1;
  long long lift_ticks = 0;
  for (int i = 0; i < kWheels; ++i) {
    const auto& w = st.wheel[static_cast<unsigned>(i)];
    lift_ticks += w.lift_ticks;
    if (w.has_dq_2m && (worst_2m < 0 || w.dq_2m_max > st.wheel[static_cast<unsigned>(worst_2m)].dq_2m_max))
      worst_2m = i;
  }
  if (worst_2m >= 0) {
    const double dq = st.wheel[static_cast<unsigned>(worst_2m)].dq_2m_max;
    fmt::print(out, "worst Y/Q as a 2 m sliding mean (the monitor's processing): {:.4f} on wheel {} ({} 0.8)\n", dq,
               model::wheel_name(worst_2m), dq >= 0.8 ? "AT OR ABOVE" : "below");
  }
  fmt::print(out, "wheel lift: {} wheel-ticks\n", lift_ticks);
  double unload = 0.0;
  int unload_wheel = 0;
  for (int i = 0; i < kWheels; ++i) {
    if (st.wheel[static_cast<unsigned>(i)].unloading_max > unload) {
      unload = st.wheel[static_cast<unsigned>(i)].unloading_max;
      unload_wheel = i;
    }
  }
  fmt::print(out, "largest wheel unloading dQ/Q: {:.3f} on wheel {} ({} the 0.9 limit: Q >= 10 % of static)\n", unload,
             model::wheel_name(unload_wheel), unload >= 0.9 ? "AT OR ABOVE" : "below");
  fmt::print(out, "largest axle lateral force |sum Y|: {:.2f} kN\n", st.sum_y_abs_max_N / 1e3);
  fmt::print(out, "model status: {} resets, {} ticks outside the proven envelope\n", st.reset_ticks,
             st.outside_envelope_ticks);
}

}  // namespace

std::string simulate_csv_header() {
  std::string h = "t_s,speed_mps";
  for (int i = 0; i < kWheels; ++i) {
    const auto n = model::wheel_name(i);
    h += fmt::format(",Y_{0}_N,Q_{0}_N,dq_{0}", n);
  }
  for (int i = 1; i <= kWheelsets; ++i) h += fmt::format(",y_w{0}_m,psi_w{0}_rad", i);
  h += ",dq_max,dq_max_wheel,status";
  return h;
}

std::string validate(const SimulateOptions& o) {
  if (!std::isfinite(o.speed_kmh) || o.speed_kmh < 0.0 || o.speed_kmh > 700.0)
    return fmt::format("--speed-kmh {}: must be in [0, 700]", o.speed_kmh);
  if (o.radius_m && (!std::isfinite(*o.radius_m) || std::fabs(*o.radius_m) < 100.0))
    return fmt::format("--radius-m {}: |R| must be at least 100 m (omit it for straight track)", *o.radius_m);
  if (!std::isfinite(o.cant_mm) || o.cant_mm < 0.0 || o.cant_mm > 200.0)
    return fmt::format("--cant-mm {}: must be in [0, 200]", o.cant_mm);
  if (o.cant_mm > 0.0 && !o.radius_m) return "--cant-mm: cant needs a curve (--radius-m)";
  if (!std::isfinite(o.seconds) || o.seconds <= 0.0 || o.seconds > 3600.0)
    return fmt::format("--seconds {}: must be in (0, 3600]", o.seconds);
  if (!std::isfinite(o.y0_mm) || std::fabs(o.y0_mm) > 30.0)
    return fmt::format("--y0-mm {}: must be within +-30", o.y0_mm);
  if (o.every < 1) return fmt::format("--every {}: must be >= 1", o.every);
  return "";
}

int run_simulate(const SimulateOptions& o, std::FILE* out, std::FILE* err) {
  if (const std::string why = validate(o); !why.empty()) {
    fmt::print(err, "derail simulate: {}\n", why);
    return 2;
  }
  const RunChoiceResult choice = resolve_run_choice(o.vehicle, o.irregularity, "simulate", err);
  if (!choice.ok) return 2;
  const IrregularityChoiceResult& irregularity = choice.irregularity;
  model::Vehicle vehicle(choice.vehicle.params, choice.vehicle.contact_table);
  model::VehicleState s0;
  for (int i = 0; i < kWheelsets; ++i) s0.pos(model::VehicleState::wheelset(i), model::Dof::y) = o.y0_mm * 1e-3;
  vehicle.set_state(s0);

  const double V = model::kmh_to_mps(o.speed_kmh);
  const double curvature = o.radius_m ? 1.0 / *o.radius_m : 0.0;
  const double cant = o.radius_m ? model::cant_angle_rad(o.cant_mm * 1e-3, curvature) : 0.0;
  model::TrackInput input = model::TrackInput::uniform(V, curvature, cant);
  const auto ticks = static_cast<long long>(std::llround(o.seconds / model::Vehicle::kTick_s));

  // Time 0 is evaluated with the run's own input (speed, curve and, with an irregularity, the
  // rails at distance 0), not with the standstill the vehicle was constructed at.
  if (irregularity.track) track::apply_irregularity(*irregularity.track, vehicle.dynamics().topology(), 0.0, V, input);
  vehicle.evaluate(input);

  const bool csv = !o.csv.empty();
  std::string text;
  if (csv) {
    text.reserve(static_cast<std::size_t>(ticks / o.every + 2) * 420);
    text += simulate_csv_header();
    text += '\n';
    append_row(text, 0.0, V, vehicle);
  }
  RunStatistics stats;
  SteadyWindow steady;
  steady.from_s = o.seconds - std::fmin(1.0, 0.2 * o.seconds);
  double reset_at_s = -1.0;
  for (long long k = 1; k <= ticks; ++k) {
    if (irregularity.track) {
      // The carbody starts at distance 0; the inputs of a tick are those at its start.
      track::apply_irregularity(*irregularity.track, vehicle.dynamics().topology(), V * vehicle.time_s(), V, input);
    }
    const model::TickOutput& t = vehicle.step(input);
    if (t.status & model::kStatusNoContactTable) {
      fmt::print(err, "derail simulate: profile contact, but the model knows no contact table with hash {:016x}\n",
                 vehicle.dynamics().params().contact_table_hash);
      return 1;
    }
    stats.add(t, V);
    // A reset is the vehicle leaving the rails: the run stops there (its row is the last one), it
    // does not go on from rest as if nothing had happened.
    const bool reset = (t.status & model::kStatusModelReset) != 0;
    if (!reset && vehicle.time_s() >= steady.from_s - 1e-9) steady.add(t);
    if (csv && (k % o.every == 0 || reset)) append_row(text, vehicle.time_s(), V, vehicle);
    if (reset) {
      reset_at_s = vehicle.time_s();
      break;
    }
  }
  // A reset run is reported as such, with its own exit status (kInvalidRunStatus), never as a
  // result below a limit.
  const int done = reset_at_s >= 0.0 ? kInvalidRunStatus : 0;
  if (reset_at_s >= 0.0) fmt::print(err, "derail simulate: {}; the run stops there\n", invalid_run_text(reset_at_s));
  if (!csv) {
    print_summary(out, o, vehicle, stats, steady, curvature, cant, reset_at_s);
    return done;
  }
  if (const std::string error = files::write_output(o.csv, text, out); !error.empty()) {
    fmt::print(err, "derail simulate: --csv {}\n", error);
    return 1;
  }
  return done;
}

}  // namespace derail::tools
