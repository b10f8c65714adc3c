#include "derail/tools/monitor_run_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"

namespace derail::tools {
namespace {

// A frame decoded with a fresh receiver: CRC and ranges checked, the counter not (a log may miss
// frames; that does not make the others wrong).
template <class Msg>
bool decode_fresh(const can::CanFrame& frame, Msg& out) {
  can::E2eReceiver fresh;
  return can::decode(frame, fresh, out).accepted();
}

// `use(m)` with the frame decoded as Msg, when it decodes (a frame that does not is left out).
template <class Msg, class Use>
void on_decoded(const can::CanFrame& frame, Use use) {
  Msg m;
  if (decode_fresh(frame, m)) use(m);
}

std::string gp_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

MonitorRunSeriesBuilder::MonitorRunSeriesBuilder(std::int64_t first_ns, std::int64_t last_ns, std::size_t max_rows)
    : first_ns_(first_ns), column_ns_(0) {
  // About one row a tick (a DerailmentStatus each); two rows a column when there are more.
  constexpr std::int64_t kTick_ns = 5'000'000;
  const std::int64_t span_ns = last_ns > first_ns ? last_ns - first_ns : 0;
  const std::int64_t columns = static_cast<std::int64_t>(max_rows < 4 ? 2 : max_rows / 2);
  if (span_ns / kTick_ns + 2 > static_cast<std::int64_t>(max_rows)) column_ns_ = span_ns / columns + 1;
}

void MonitorRunSeriesBuilder::input(const can::CanFrame& frame, std::int64_t time_ns) {
  if (frame.id == static_cast<std::uint32_t>(can::MessageId::vehicle_motion)) {
    can::VehicleMotion m;
    if (!decode_fresh(frame, m) || !m.valid) return;
    if (have_motion_) motion_distance_m_ += speed_mps_ * static_cast<double>(time_ns - motion_ns_) * 1e-9;
    have_motion_ = true;
    motion_ns_ = time_ns;
    speed_mps_ = m.speed_kmh / 3.6;
  } else if (frame.id == static_cast<std::uint32_t>(can::MessageId::track_geometry)) {
    can::TrackGeometry g;
    if (!decode_fresh(frame, g) || !g.valid) return;
    have_geometry_ = true;
    curvature_per_m_ = g.curvature_per_m;
    cant_mm_ = g.cant_mm;
  }
}

void MonitorRunSeriesBuilder::output(const can::CanFrame& frame, std::int64_t time_ns) {
  switch (static_cast<can::MessageId>(frame.id)) {
    case can::MessageId::derailment_status:
      on_decoded<can::DerailmentStatus>(frame, [&](const can::DerailmentStatus& st) { start_row(st, time_ns); });
      break;
    case can::MessageId::derailment_wheels_a:
      on_decoded<can::DerailmentWheelsA>(
          frame, [&](const can::DerailmentWheelsA& w) { std::copy(w.dq.begin(), w.dq.end(), row_.dq.begin()); });
      break;
    case can::MessageId::derailment_wheels_b:
      on_decoded<can::DerailmentWheelsB>(
          frame, [&](const can::DerailmentWheelsB& w) { std::copy(w.dq.begin(), w.dq.end(), row_.dq.begin() + 4); });
      break;
    case can::MessageId::axle_forces:
      on_decoded<can::AxleForces>(frame, [&](const can::AxleForces& a) { row_.sum_y_kN = a.sum_y_kN; });
      break;
    case can::MessageId::derailment_criteria_b:
      on_decoded<can::DerailmentCriteriaB>(frame, [&](const can::DerailmentCriteriaB& b) {
        row_.unloading = b.unloading_max;
        row_.track_shift_kN = b.track_shift_kN;
      });
      break;
    case can::MessageId::derailment_alert:
      on_decoded<can::DerailmentAlert>(
          frame, [&](const can::DerailmentAlert& a) { row_.safe_speed_kmh = safe_kmh_ = a.safe_speed_kmh; });
      break;
    case can::MessageId::derailment_limits:
      on_decoded<can::DerailmentLimits>(frame, [&](const can::DerailmentLimits& l) { keep_limits(l); });
      break;
    default: break;
  }
}

void MonitorRunSeriesBuilder::start_row(const can::DerailmentStatus& st, std::int64_t time_ns) {
  Row next;
  // What a tick does not send again holds (wheels, axles and criteria come every tick).
  if (have_row_) {
    close_row();
    next.dq = row_.dq;
    next.sum_y_kN = row_.sum_y_kN;
    next.unloading = row_.unloading;
    next.track_shift_kN = row_.track_shift_kN;
  }
  next.time_s = static_cast<double>(time_ns - first_ns_) * 1e-9;
  next.distance_m =
      have_motion_ ? motion_distance_m_ + speed_mps_ * static_cast<double>(time_ns - motion_ns_) * 1e-9 : 0.0;
  next.level = static_cast<int>(st.level);
  next.speed_kmh = have_motion_ ? speed_mps_ * 3.6 : 0.0;
  next.safe_speed_kmh = safe_kmh_;
  if (have_geometry_) {
    next.curvature_per_km = curvature_per_m_ * 1e3;
    next.cant_mm = cant_mm_;
  }
  row_ = next;
  have_row_ = true;
}

void MonitorRunSeriesBuilder::keep_limits(const can::DerailmentLimits& l) {
  series_.caution_dq = l.caution_dq;
  series_.warning_dq = l.warning_dq;
  series_.critical_dq = l.critical_dq;
  series_.wheel_nadal = l.wheel_nadal;
  series_.track_shift_kN = l.track_shift_kN;
}

void MonitorRunSeriesBuilder::close_row() {
  if (column_ns_ == 0) {
    series_.rows.push_back(row_);
    return;
  }
  const std::int64_t column = static_cast<std::int64_t>(std::llround(row_.time_s * 1e9)) / column_ns_;
  if (column != column_) {
    emit_column();
    column_ = column;
    column_rows_ = 0;
    low_ = high_ = column_first_ = row_;
  }
  ++column_rows_;
  const auto lo = [](double& a, double b) { a = std::min(a, b); };
  const auto hi = [](double& a, double b) { a = std::max(a, b); };
  for (std::size_t i = 0; i < 8; ++i) lo(low_.dq[i], row_.dq[i]), hi(high_.dq[i], row_.dq[i]);
  for (std::size_t i = 0; i < 4; ++i) lo(low_.sum_y_kN[i], row_.sum_y_kN[i]), hi(high_.sum_y_kN[i], row_.sum_y_kN[i]);
  lo(low_.unloading, row_.unloading), hi(high_.unloading, row_.unloading);
  lo(low_.track_shift_kN, row_.track_shift_kN), hi(high_.track_shift_kN, row_.track_shift_kN);
  lo(low_.speed_kmh, row_.speed_kmh), hi(high_.speed_kmh, row_.speed_kmh);
  lo(low_.safe_speed_kmh, row_.safe_speed_kmh), hi(high_.safe_speed_kmh, row_.safe_speed_kmh);
  lo(low_.curvature_per_km, row_.curvature_per_km), hi(high_.curvature_per_km, row_.curvature_per_km);
  lo(low_.cant_mm, row_.cant_mm), hi(high_.cant_mm, row_.cant_mm);
  low_.level = high_.level = std::max(high_.level, row_.level);
  // The column is drawn from its first row's place to its last's.
  low_.distance_m = column_first_.distance_m;
  low_.time_s = column_first_.time_s;
  high_.distance_m = row_.distance_m;
  high_.time_s = row_.time_s;
}

void MonitorRunSeriesBuilder::emit_column() {
  if (column_rows_ == 0) return;
  series_.rows.push_back(low_);
  if (column_rows_ > 1) series_.rows.push_back(high_);
  column_rows_ = 0;
}

MonitorRunSeries MonitorRunSeriesBuilder::finish() {
  MonitorRunSeries s = series_;
  if (have_row_) {
    // On a copy: the builder can go on.
    MonitorRunSeriesBuilder rest = *this;
    rest.close_row();
    rest.emit_column();
    s.rows = std::move(rest.series_.rows);
  }
  return s;
}

MonitorRunSeries monitor_run_series(const std::vector<candump::LoggedFrame>& input,
                                    const std::vector<candump::LoggedFrame>& output) {
  if (input.empty()) return {};
  MonitorRunSeriesBuilder b(input.front().time_ns, input.back().time_ns);
  std::size_t next_input = 0;
  for (const candump::LoggedFrame& f : output) {
    for (; next_input < input.size() && input[next_input].time_ns <= f.time_ns; ++next_input) {
      if (const candump::CanFrameConversion c = candump::to_can_frame(input[next_input]); c.ok()) {
        b.input(c.frame, input[next_input].time_ns);
      }
    }
    if (const candump::CanFrameConversion c = candump::to_can_frame(f); c.ok()) b.output(c.frame, f.time_ns);
  }
  return b.finish();
}

PlotResult plot_monitor_run(const std::string& path, const std::vector<candump::LoggedFrame>& input,
                            const std::vector<candump::LoggedFrame>& output, const std::string& title) {
  return plot_monitor_run(path, monitor_run_series(input, output), title);
}

PlotResult plot_monitor_run(const std::string& path, const MonitorRunSeries& s, const std::string& title) {
  if (s.rows.empty()) {
    PlotResult r;
    r.message = fmt::format("--plot {}: the output log has no DerailmentStatus frame to draw", path);
    return r;
  }
  PlotData data{"run.dat", {}};
  data.text.reserve(s.rows.size() * 200);
  for (const MonitorRunSeries::Row& r : s.rows) {
    fmt::format_to(std::back_inserter(data.text), "{:.3f} {:.3f} {}", r.distance_m, r.time_s, r.level);
    for (double v : r.dq) fmt::format_to(std::back_inserter(data.text), " {:.4f}", v);
    fmt::format_to(std::back_inserter(data.text), " {:.4f}", r.unloading);
    for (double v : r.sum_y_kN) fmt::format_to(std::back_inserter(data.text), " {:.2f}", v);
    fmt::format_to(std::back_inserter(data.text), " {:.2f} {:.2f} {:.2f} {:.5f} {:.2f}\n", r.track_shift_kN,
                   r.speed_kmh, r.safe_speed_kmh, r.curvature_per_km, r.cant_mm);
  }
  // The alert level as bands behind every panel: one rectangle per stretch above normal.
  std::string bands;
  int object = 1;
  const auto colour = [](int level) { return level == 1 ? "#ffd84d" : level == 2 ? "#ff9933" : "#ff3b3b"; };
  for (std::size_t i = 0; i < s.rows.size();) {
    const int level = s.rows[i].level;
    std::size_t j = i;
    while (j + 1 < s.rows.size() && s.rows[j + 1].level == level) ++j;
    if (level > 0) {
      bands += fmt::format(
          "set object {} rect from {:.3f}, graph 0 to {:.3f}, graph 1 behind fc rgb '{}' fs transparent solid {} "
          "noborder\n",
          object++, s.rows[i].distance_m, s.rows[j].distance_m + 1e-3, colour(level),
          level == 1   ? 0.30
          : level == 2 ? 0.35
                       : 0.30);
    }
    i = j + 1;
  }
  const double x_max = s.rows.back().distance_m;
  const double caution = s.caution_dq > 0 ? s.caution_dq : 0.65;
  const double warning = s.warning_dq > 0 ? s.warning_dq : 0.8;
  const double critical = s.critical_dq > 0 ? s.critical_dq : 1.2;
  static constexpr std::array<const char*, 8> kWheelColour{"#1f4e9c", "#6aa5e8", "#1b7a2f", "#7fd18b",
                                                           "#8c3d9e", "#d39be0", "#8a5a00", "#e0b050"};
  static constexpr std::array<const char*, 8> kWheelName{"1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"};
  double speed_max = 0.0, sum_y_min = 0.0, sum_y_max = 0.0, dq_min = 0.0;
  for (const MonitorRunSeries::Row& r : s.rows) {
    speed_max = std::max(speed_max, r.speed_kmh);
    for (double v : r.dq) dq_min = std::min(dq_min, v);
    for (double v : r.sum_y_kN) {
      sum_y_min = std::min(sum_y_min, v);
      sum_y_max = std::max(sum_y_max, v);
    }
  }
  std::string gp;
  gp += "set termoption noenhanced\nset datafile missing 'nan'\n";
  gp += bands;
  gp += fmt::format("set multiplot layout 5,1 title {} font ',15'\n", gp_quoted(title));
  gp += fmt::format("set xrange [0:{:.3f}]\nset grid xtics ytics lc rgb '#d0d0d0'\n", x_max);
  gp += "set lmargin 11\nset rmargin 22\nset tmargin 1.2\nset bmargin 1.2\n";
  gp += "set key outside right top vertical Left reverse samplen 2 spacing 1.0 font ',10'\n";
  gp += "set format x ''\n";
  // 1. Y/Q of every wheel, the thresholds and Nadal; the bands' legend.
  gp += fmt::format("set ylabel 'processed Y/Q'\nset yrange [{:.2f}:{:.3f}]\n",
                    std::max(-2.0, std::min(-0.1, dq_min - 0.05)), std::max(1.35, critical + 0.15));
  gp += "plot ";
  for (std::size_t w = 0; w < 8; ++w) {
    gp += fmt::format("'run.dat' using 1:{} with lines lw 1.4 lc rgb '{}' title 'Y/Q {}', ", 4 + w, kWheelColour[w],
                      kWheelName[w]);
  }
  gp += fmt::format(
      "{0:.3f} with lines lw 2 dt 2 lc rgb '#c9a000' title 'caution {0:.2f}', "
      "{1:.3f} with lines lw 2 dt 2 lc rgb '#e07000' title 'warning {1:.2f}', "
      "{2:.3f} with lines lw 2 dt 2 lc rgb '#d00000' title 'critical {2:.2f}'",
      caution, warning, critical);
  if (s.wheel_nadal > 0) {
    gp += fmt::format(", {0:.3f} with lines lw 2 dt 4 lc rgb '#7a1fa2' title 'Nadal (FRA) {0:.2f}'", s.wheel_nadal);
  }
  gp +=
      ", keyentry with boxes fs solid 0.5 fc rgb '#ffd84d' title 'level caution'"
      ", keyentry with boxes fs solid 0.5 fc rgb '#ff9933' title 'level warning'"
      ", keyentry with boxes fs solid 0.5 fc rgb '#ff3b3b' title 'level critical'\n";
  // 2. Unloading.
  gp += "set ylabel \"largest unloading\\n(Q0 - Q) / Q0\"\nset yrange [-0.1:1.1]\n";
  gp +=
      "plot 'run.dat' using 1:12 with lines lw 2 lc rgb '#1f4e9c' title 'unloading', "
      "0.9 with lines lw 2 dt 2 lc rgb '#d00000' title 'FRA limit 0.9'\n";
  // 3. Sum Y per axle and the EN 14363 2 m mean with its limit.
  const double limit_kN = s.track_shift_kN > 0 ? s.track_shift_kN : 0.0;
  gp += fmt::format("set ylabel 'Sum Y (kN)'\nset yrange [{:.1f}:{:.1f}]\n", std::min(-5.0, 1.1 * sum_y_min),
                    std::max(1.2 * limit_kN, 1.1 * sum_y_max + 5.0));
  gp += "plot ";
  static constexpr std::array<const char*, 4> kAxleColour{"#1f4e9c", "#1b7a2f", "#8c3d9e", "#8a5a00"};
  for (std::size_t a = 0; a < 4; ++a)
    gp += fmt::format("'run.dat' using 1:{} with lines lw 1.2 lc rgb '{}' title 'Sum Y axle {}', ", 13 + a,
                      kAxleColour[a], a + 1);
  gp += "'run.dat' using 1:17 with lines lw 2.5 lc rgb 'black' title '|Sum Y| 2 m, worst'";
  if (s.track_shift_kN > 0) {
    gp +=
        fmt::format(", {0:.2f} with lines lw 2 dt 2 lc rgb '#d00000' title 'track shift {0:.1f} kN'", s.track_shift_kN);
    if (sum_y_min < -0.5 * s.track_shift_kN)
      gp += fmt::format(", -{0:.2f} with lines lw 2 dt 2 lc rgb '#d00000' notitle", s.track_shift_kN);
  }
  gp += "\n";
  // 4. Speed and the driver advisory.
  // The advisory is drawn up to 1.3 x the highest speed (on straight track it can be 650 km/h).
  gp += fmt::format("set ylabel 'km/h'\nset yrange [0:{:.0f}]\n", std::max(50.0, 1.3 * speed_max));
  gp +=
      "plot 'run.dat' using 1:18 with lines lw 2.5 lc rgb 'black' title 'speed', "
      "'run.dat' using 1:($19 < 0 ? NaN : $19) with lines lw 2.5 dt 1 lc rgb '#1b7a2f' title 'safe speed (advisory)'\n"
      "unset yrange\n";
  // 5. Curvature and cant.
  gp += "set format x '%g'\nset xlabel 'distance (m)'\nset bmargin 3\n";
  gp += "set ylabel 'curvature (1/km)'\nset yrange [*:*]\nset y2label 'cant (mm)'\nset y2tics\nset ytics nomirror\n";
  gp +=
      "plot 'run.dat' using 1:20 with lines lw 2 lc rgb '#1f4e9c' title 'curvature (1/km)', "
      "'run.dat' using 1:21 axes x1y2 with lines lw 2 lc rgb '#8a5a00' title 'cant (mm)'\n";
  gp += "unset multiplot\n";
  return run_gnuplot(path, 1400, 1650, gp, {data}, "Sans,11");
}

}  // namespace derail::tools
