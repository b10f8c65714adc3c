#pragma once
// Per-wheel statistics over a run: what `derail simulate` summarises (and later sweeps report).
#include <array>

#include "derail/model/tick_output.hpp"
#include "derail/monitor/dq_processor.hpp"

namespace derail::tools {

struct WheelStatistics {
  double dq_max = 0.0;
  double dq_sum = 0.0;
  double dq_sum_sq = 0.0;
  long long dq_samples = 0;  // ticks with the wheel on the rail
  double unloading_max = 0.0;
  double dq_2m_max = 0.0;  // largest Y/Q as a 2 m sliding mean by distance (the monitor's processing)
  bool has_dq_2m = false;
  long long flange_ticks = 0;
  long long lift_ticks = 0;
  double dq_rms() const;
  double dq_mean() const;
};

struct RunStatistics {
  std::array<WheelStatistics, model::kWheels> wheel{};
  long long ticks = 0;
  long long reset_ticks = 0;
  long long invalid_input_ticks = 0;
  long long outside_envelope_ticks = 0;
  double sum_y_abs_max_N = 0.0;

  // One tick at this speed (the distance it covers feeds the 2 m mean).
  void add(const model::TickOutput& out, double speed_mps);

 private:
  monitor::DqProcessor processor_;  // default: the 2 m sliding mean by distance
};

}  // namespace derail::tools
