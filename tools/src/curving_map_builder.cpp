#include "derail/tools/curving_map_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "derail/model/fnv1a.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/monitor/dq_processor.hpp"
#include "derail/tools/parallel_for.hpp"

namespace derail::tools {

using monitor::CellOperatingPoint;
using monitor::CurvingCell;
using monitor::CurvingMap;
using monitor::CurvingMapGrid;
using monitor::QualityCell;
using monitor::QualityStatistics;
using monitor::TrackQualityClass;

namespace {

std::uint32_t whole_sections(double length_m, const QualityStatistics& st) {
  const double usable = length_m - st.lead_in_m - st.settle_m;
  if (!(usable >= st.section_m) || !(st.section_m > 0.0)) return 0;
  return static_cast<std::uint32_t>(std::floor(usable / st.section_m));
}

}  // namespace

QualityClassInput spectrum_quality_class(track::Spectrum spectrum, std::uint64_t first_seed, std::uint32_t seeds,
                                         const QualityStatistics& statistics) {
  QualityClassInput q;
  TrackQualityClass& d = q.definition;
  d.code = spectrum == track::Spectrum::german_low ? monitor::kQualityGermanLow : monitor::kQualityGermanHigh;
  d.name = monitor::make_quality_name(monitor::builtin_quality_name(d.code));
  d.source = monitor::QualitySource::spectrum;
  d.first_seed = first_seed;
  d.seeds = seeds;
  d.statistics = statistics;
  for (std::uint32_t i = 0; i < seeds; ++i) {
    track::IrregularityResult g = track::TrackIrregularity::from_spectrum(spectrum, first_seed + i);
    g.track.set_lead_in(statistics.lead_in_m);
    d.sections_per_run = whole_sections(g.track.length_m(), statistics);
    q.runs.push_back(std::make_shared<const track::TrackIrregularity>(std::move(g.track)));
  }
  return q;
}

MeasuredQualityClass measured_quality_class(monitor::TrackQualityCode code, const std::string& name,
                                            const track::TrackIrregularity& measured,
                                            const QualityStatistics& statistics) {
  MeasuredQualityClass r;
  if (code < monitor::kQualityMeasuredFirst || code > monitor::kQualityMeasuredLast) {
    r.error = "a measured class needs a code 16 ... 31";
    return r;
  }
  if (name.empty() || name.size() >= monitor::kQualityNameBytes ||
      std::any_of(name.begin(), name.end(), [](char c) { return c <= ' ' || c > '~'; })) {
    r.error = "a class name is 1 ... 15 printable characters without spaces";
    return r;
  }
  if (monitor::builtin_quality_name(monitor::kQualityIdeal) == name ||
      monitor::builtin_quality_name(monitor::kQualityGermanLow) == name ||
      monitor::builtin_quality_name(monitor::kQualityGermanHigh) == name) {
    r.error = "'" + name + "' is a built-in class's name";
    return r;
  }
  TrackQualityClass& d = r.input.definition;
  d.code = code;
  d.name = monitor::make_quality_name(name.c_str());
  d.source = monitor::QualitySource::measured;
  d.seeds = 1;
  d.statistics = statistics;
  d.sections_per_run = whole_sections(measured.length_m(), statistics);
  if (d.sections_per_run == 0) {
    r.error = "the measured irregularity is shorter than the lead-in, the settling distance and one section";
    return r;
  }
  model::Fnv1a h;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    h.add(measured.distance_at(i));
    for (double x : measured.values_at(i)) h.add(x);
  }
  d.source_hash = h.h;
  track::TrackIrregularity t = measured;
  t.set_lead_in(statistics.lead_in_m);
  r.input.runs.push_back(std::make_shared<const track::TrackIrregularity>(std::move(t)));
  return r;
}

double percentile_nearest_rank(std::vector<double> samples, double percentile) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const double n = static_cast<double>(samples.size());
  const auto rank = static_cast<std::size_t>(std::ceil(percentile / 100.0 * n));
  return samples[std::clamp<std::size_t>(rank, 1, samples.size()) - 1];
}

double estimated_maximum(const std::vector<double>& v, double k_sigma) {
  if (v.empty()) return 0.0;
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  if (v.size() < 2) return mean;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return mean + k_sigma * std::sqrt(ss / static_cast<double>(v.size() - 1));
}

IrregularCurveRun simulate_irregular_curve(const model::VehicleParams& params, const CurvingMapGrid& grid,
                                           const QualityClassInput& quality, double speed_mps, double curvature_per_m,
                                           double cant_rad, const model::ContactGeometry* contact_table) {
  IrregularCurveRun r;
  QualityCell& c = r.cell;
  c.outside_envelope =
      speed_mps > model::Vehicle::kEnvelopeMaxSpeed_mps || speed_mps > grid.max_cell_speed_mps * (1.0 + 1e-9);
  if (c.outside_envelope || !(speed_mps > 0.0)) {
    c.outside_envelope = true;
    c.dq_max = CurvingMap::kUnsafeDq;
    c.unloading_max = 1.0;
    return r;
  }
  const TrackQualityClass& d = quality.definition;
  const QualityStatistics& st = d.statistics;
  const double kappa = std::fabs(curvature_per_m);
  const double cant = std::fabs(cant_rad);
  const double tick = model::Vehicle::kTick_s;
  const long transition_ticks = std::max(1L, static_cast<long>(std::llround(grid.transition_m / speed_mps / tick)));
  // The curve is entered on ideal track as in the steady run; the irregularity starts where the
  // curve is complete, ramped in over the lead-in; sections follow after the settling distance.
  const double irregular_from_m = static_cast<double>(transition_ticks) * tick * speed_mps;
  const double sections_from_m = irregular_from_m + st.lead_in_m + st.settle_m;
  const std::uint32_t n = d.sections_per_run;
  for (const auto& run : quality.runs) {
    model::Vehicle v(params, contact_table);
    monitor::DqProcessor processor;
    monitor::DqProcessor::WheelValues dq_tick{};
    monitor::DqProcessor::WheelFlags has_value{};
    std::vector<double> dq_samples, unloading_samples;
    std::uint32_t section = 0;
    const auto close_section = [&] {
      r.section_dq.push_back(percentile_nearest_rank(dq_samples, st.percentile));
      r.section_unloading.push_back(percentile_nearest_rank(unloading_samples, st.percentile));
      dq_samples.clear();
      unloading_samples.clear();
      ++section;
    };
    for (long t = 0; section < n; ++t) {
      const bool ramping = t < transition_ticks;
      const double ramp = ramping ? static_cast<double>(t) / static_cast<double>(transition_ticks) : 1.0;
      const double rate = ramping ? 1.0 / (static_cast<double>(transition_ticks) * tick) : 0.0;
      const double s_m = static_cast<double>(t) * tick * speed_mps;
      model::TrackInput in =
          model::TrackInput::uniform(speed_mps, ramp * kappa, ramp * cant, rate * kappa, rate * cant);
      track::apply_irregularity(*run, v.dynamics().topology(), run->start_m() + (s_m - irregular_from_m), speed_mps,
                                in);
      const model::TickOutput& out = v.step(in);
      r.simulated_s += tick;
      if ((out.status & model::kStatusModelReset) != 0 || v.resets() > 0) {
        c.reset = true;
        c.dq_max = CurvingMap::kUnsafeDq;
        c.unloading_max = 1.0;
        return r;
      }
      processor.update_tick(out, speed_mps, tick, dq_tick, has_value);
      const double s_end_m = s_m + tick * speed_mps;
      if (s_end_m <= sections_from_m) continue;
      if ((out.status & model::kStatusWheelLift) != 0) c.wheel_lift = true;
      double worst = 0.0;
      bool any = false;
      for (std::size_t w = 0; w < dq_tick.size(); ++w) {
        if (!has_value[w]) continue;
        worst = any ? std::max(worst, dq_tick[w]) : dq_tick[w];
        any = true;
      }
      dq_samples.push_back(any ? worst : 0.0);
      unloading_samples.push_back(out.unloading_max);
      if (s_end_m >= sections_from_m + static_cast<double>(section + 1) * st.section_m) close_section();
    }
  }
  c.dq_max = estimated_maximum(r.section_dq, st.k_sigma);
  c.unloading_max = estimated_maximum(r.section_unloading, st.k_sigma);
  if (c.wheel_lift) c.unloading_max = 1.0;
  return r;
}

CurvingCell simulate_steady_curve(const model::VehicleParams& params, const CurvingMapGrid& grid, double speed_mps,
                                  double curvature_per_m, double cant_rad,
                                  const model::ContactGeometry* contact_table) {
  CurvingCell c;
  c.speed_mps = speed_mps;
  c.cant_rad = std::fabs(cant_rad);
  c.outside_envelope =
      speed_mps > model::Vehicle::kEnvelopeMaxSpeed_mps || speed_mps > grid.max_cell_speed_mps * (1.0 + 1e-9);
  if (c.outside_envelope) {
    c.dq_max = monitor::CurvingMap::kUnsafeDq;
    c.unloading_max = 1.0;
    return c;
  }
  model::Vehicle v(params, contact_table);
  const double kappa = std::fabs(curvature_per_m);
  const double cant = c.cant_rad;
  const auto ticks_of = [](double s) { return static_cast<long>(std::llround(s / model::Vehicle::kTick_s)); };
  const long transition_ticks = std::max(1L, ticks_of(grid.transition_m / std::max(speed_mps, 1.0)));
  const long settle_ticks = ticks_of(grid.settle_s);
  const long window_ticks = std::max(1L, ticks_of(grid.window_s));
  const long max_ticks = std::max(settle_ticks + 2 * window_ticks, ticks_of(grid.max_run_s));

  struct Window {
    double dq_hi = 0.0, dq_lo = 0.0, u_hi = 0.0, u_lo = 0.0;
    bool lift = false, any = false;
  };
  Window cur, prev;
  double entry_dq = 0.0, entry_unloading = 0.0;
  bool entry_lift = false;
  int windows = 0;
  bool reset = false;
  long t = 0;
  for (; t < max_ticks; ++t) {
    const bool ramping = t < transition_ticks;
    const double ramp = ramping ? static_cast<double>(t) / static_cast<double>(transition_ticks) : 1.0;
    // The curve terms change at a constant rate through the transition; the dampers see it.
    const double rate = ramping ? 1.0 / (static_cast<double>(transition_ticks) * model::Vehicle::kTick_s) : 0.0;
    const model::TickOutput& out =
        v.step(model::TrackInput::uniform(speed_mps, ramp * kappa, ramp * cant, rate * kappa, rate * cant));
    if ((out.status & model::kStatusModelReset) != 0 || v.resets() > 0) {
      reset = true;
      ++t;
      break;
    }
    const double dq = out.dq_max_wheel >= 0 ? out.dq_max : 0.0;
    if (t < settle_ticks) {
      entry_dq = std::max(entry_dq, dq);
      entry_unloading = std::max(entry_unloading, out.unloading_max);
      entry_lift = entry_lift || (out.status & model::kStatusWheelLift) != 0;
      continue;
    }
    if (!cur.any) {
      cur.dq_hi = cur.dq_lo = dq;
      cur.u_hi = cur.u_lo = out.unloading_max;
      cur.any = true;
    } else {
      cur.dq_hi = std::max(cur.dq_hi, dq);
      cur.dq_lo = std::min(cur.dq_lo, dq);
      cur.u_hi = std::max(cur.u_hi, out.unloading_max);
      cur.u_lo = std::min(cur.u_lo, out.unloading_max);
    }
    if ((out.status & model::kStatusWheelLift) != 0) cur.lift = true;
    if ((t - settle_ticks + 1) % window_ticks != 0) continue;
    // A window is complete.
    ++windows;
    const double tol = grid.steady_tolerance;
    // Not growing (a transient decaying from above is accepted: its maxima are conservative) and
    // not oscillating.
    const bool steady = windows >= 2 && !cur.lift && !prev.lift && cur.dq_hi <= prev.dq_hi + tol &&
                        cur.u_hi <= prev.u_hi + tol && cur.dq_hi - cur.dq_lo <= tol && cur.u_hi - cur.u_lo <= tol;
    if (windows >= 2) {
      c.dq_max = std::max(cur.dq_hi, prev.dq_hi);
      c.unloading_max = std::max(cur.u_hi, prev.u_hi);
      c.wheel_lift = cur.lift || prev.lift;
    }
    if (steady) {
      c.steady = true;
      ++t;
      break;
    }
    prev = cur;
    cur = Window{};
  }
  c.run_s = static_cast<double>(t) * model::Vehicle::kTick_s;
  c.dq_max = std::max(c.dq_max, entry_dq);
  c.unloading_max = std::max(c.unloading_max, entry_unloading);
  c.wheel_lift = c.wheel_lift || entry_lift;
  if (c.wheel_lift) c.unloading_max = 1.0;
  if (reset) {
    c.reset = true;
    c.dq_max = monitor::CurvingMap::kUnsafeDq;
    c.unloading_max = 1.0;
  }
  return c;
}

long curving_map_runs(const CurvingMapGrid& grid, std::size_t quality_classes) {
  const auto cells = static_cast<long>((grid.curvature_per_m.size() - 1) * grid.unbalanced_mps2.size()) + 1;
  return cells * (1 + static_cast<long>(quality_classes));
}

CurvingMapBuild build_curving_map(const model::VehicleParams& params, const CurvingMapGrid& grid,
                                  const std::vector<QualityClassInput>& classes, int threads,
                                  const model::ContactGeometry* contact_table, const std::function<void()>& cell_done) {
  CurvingMapBuild r;
  if (const char* why = grid.invalid_reason(); why[0] != '\0') {
    r.error = std::string("curving map grid: ") + why;
    return r;
  }
  const auto start = std::chrono::steady_clock::now();
  auto map = std::make_unique<CurvingMap>(grid);
  for (const QualityClassInput& q : classes) {
    if (q.runs.empty() || q.definition.sections_per_run == 0 || !map->add_quality_class(q.definition)) {
      r.error = "track quality class '" + std::string(q.definition.name.data()) +
                "': no runs or sections, a duplicate code, or more classes than a map holds";
      return r;
    }
  }
  const std::size_t nk = grid.curvature_per_m.size(), na = grid.unbalanced_mps2.size();
  // Straight track: one run, copied along row 0; curves: one run per cell. Job 0 is the straight run.
  const int jobs = static_cast<int>((nk - 1) * na) + 1;
  const int cells_per_class = jobs;  // the same cells again on irregular track, per class
  const auto done = [&] {
    if (cell_done) cell_done();
  };
  CurvingCell straight;
  parallel_for(jobs, threads, [&](int job) {
    if (job == 0) {
      straight = simulate_steady_curve(params, grid, grid.straight_speed_mps, 0.0, 0.0, contact_table);
      done();
      return;
    }
    const auto idx = static_cast<std::size_t>(job - 1) + na;  // rows 1.. of the table
    const std::size_t i = idx / na, j = idx % na;
    const CellOperatingPoint op = monitor::cell_operating_point(grid, grid.curvature_per_m[i], grid.unbalanced_mps2[j]);
    map->cell(i, j) =
        simulate_steady_curve(params, grid, op.speed_mps, grid.curvature_per_m[i], op.cant_rad, contact_table);
    done();
  });
  for (std::size_t j = 0; j < na; ++j) map->cell(0, j) = straight;
  // Irregular track: every cell of every class, straight track once per class (copied along row 0).
  std::vector<QualityCell> straight_q(classes.size());
  parallel_for(cells_per_class * static_cast<int>(classes.size()), threads, [&](int job) {
    const auto q = static_cast<std::size_t>(job / cells_per_class);
    const int cell = job % cells_per_class;
    if (cell == 0) {
      straight_q[q] =
          simulate_irregular_curve(params, grid, classes[q], grid.straight_speed_mps, 0.0, 0.0, contact_table).cell;
      done();
      return;
    }
    const auto idx = static_cast<std::size_t>(cell - 1) + na;
    const std::size_t i = idx / na, j = idx % na;
    const CurvingCell& steady = map->cell(i, j);
    map->quality_cell(q, i, j) = simulate_irregular_curve(params, grid, classes[q], steady.speed_mps,
                                                          grid.curvature_per_m[i], steady.cant_rad, contact_table)
                                     .cell;
    done();
  });
  for (std::size_t q = 0; q < classes.size(); ++q)
    for (std::size_t j = 0; j < na; ++j) map->quality_cell(q, 0, j) = straight_q[q];
  r.build_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.map = std::move(map);
  return r;
}

}  // namespace derail::tools
