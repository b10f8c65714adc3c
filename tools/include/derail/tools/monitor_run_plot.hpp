#pragma once
// A picture of one run of the monitor, against distance, drawn from its input and output candump
// logs alone (everything it shows travels in the frames of io/derail.dbc), by gnuplot:
//   1. the processed Y/Q of every wheel (DerailmentWheelsA/B) with the caution, warning and
//      critical thresholds and the FRA Nadal limit (DerailmentLimits);
//   2. the largest wheel unloading (DerailmentCriteriaB) with FRA's 0.9 (Q at 10 % of static);
//   3. Sum Y of every axle (AxleForces) and the EN 14363 2 m mean (DerailmentCriteriaB) with the
//      track-shift limit;
//   4. the speed (VehicleMotion) and the driver advisory (DerailmentAlert's safe speed);
//   5. curvature and cant (TrackGeometry);
// with the alert level (DerailmentStatus) as coloured bands behind every panel. The distance is the
// integral of the logged speed over the logged time, as the monitor's track follower integrates it.
// `derail replay --plot` and `derail-hil run --report` draw it. A run of any length: the series is
// built as the run goes (MonitorRunSeriesBuilder) and decimated to the picture's resolution, each
// column of time keeping the lowest and the highest value of every series (the peaks stay).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "derail/can/can_frame.hpp"
#include "derail/can/messages.hpp"
#include "derail/candump/logged_frame.hpp"
#include "derail/tools/gnuplot_plot.hpp"

namespace derail::tools {

// The plot's series, decoded from the logs (also what the tests check).
struct MonitorRunSeries {
  struct Row {
    double distance_m = 0.0;
    double time_s = 0.0;
    int level = 0;
    std::array<double, 8> dq{};
    double unloading = 0.0;
    std::array<double, 4> sum_y_kN{};
    double track_shift_kN = 0.0;
    double speed_kmh = 0.0;
    double safe_speed_kmh = -1.0;  // < 0 before the first DerailmentAlert
    double curvature_per_km = 0.0;
    double cant_mm = 0.0;
  };
  std::vector<Row> rows;  // one per DerailmentStatus
  // The limits of the last DerailmentLimits frame (0 when none came).
  double caution_dq = 0.0, warning_dq = 0.0, critical_dq = 0.0, wheel_nadal = 0.0, track_shift_kN = 0.0;
};

// Rows a picture keeps at most: 1400 pixels wide, a few rows a pixel; a longer run is decimated.
inline constexpr std::size_t kMaxPlotRows = 20000;

// The series as the run goes: the input frames the monitor took and its output frames, each with
// its time, in time order (the inputs of a tick before its outputs). Holds the latest speed and
// geometry and at most max_rows rows.
class MonitorRunSeriesBuilder {
 public:
  // The run's first and last frame times (the rows' time 0 and the decimation's span).
  MonitorRunSeriesBuilder(std::int64_t first_ns, std::int64_t last_ns, std::size_t max_rows = kMaxPlotRows);
  void input(const can::CanFrame& frame, std::int64_t time_ns);
  void output(const can::CanFrame& frame, std::int64_t time_ns);
  // The series so far, the row under construction included.
  MonitorRunSeries finish();

 private:
  using Row = MonitorRunSeries::Row;
  void start_row(const can::DerailmentStatus& st, std::int64_t time_ns);
  void keep_limits(const can::DerailmentLimits& l);
  void close_row();
  void emit_column();

  std::int64_t first_ns_;
  std::int64_t column_ns_;  // 0: every row kept
  MonitorRunSeries series_;
  // Speed integrated into distance, as the monitor's track follower does.
  bool have_motion_ = false;
  std::int64_t motion_ns_ = 0;
  double motion_distance_m_ = 0.0, speed_mps_ = 0.0;
  bool have_geometry_ = false;
  double curvature_per_m_ = 0.0, cant_mm_ = 0.0;
  double safe_kmh_ = -1.0;
  Row row_;
  bool have_row_ = false;
  // The column being gathered: its extremes, its first and last row.
  std::int64_t column_ = -1;
  std::size_t column_rows_ = 0;
  Row low_, high_, column_first_;
};

// The same from whole logs (the inputs merged before each output by time).
MonitorRunSeries monitor_run_series(const std::vector<candump::LoggedFrame>& input,
                                    const std::vector<candump::LoggedFrame>& output);

// Writes FILE.png or FILE.svg whole or not at all; `title` heads the picture.
PlotResult plot_monitor_run(const std::string& path, const MonitorRunSeries& series, const std::string& title);
PlotResult plot_monitor_run(const std::string& path, const std::vector<candump::LoggedFrame>& input,
                            const std::vector<candump::LoggedFrame>& output, const std::string& title);

}  // namespace derail::tools
