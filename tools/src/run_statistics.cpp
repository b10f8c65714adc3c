#include "derail/tools/run_statistics.hpp"

#include <cmath>

#include "derail/model/vehicle.hpp"

namespace derail::tools {

double WheelStatistics::dq_rms() const {
  return dq_samples > 0 ? std::sqrt(dq_sum_sq / static_cast<double>(dq_samples)) : 0.0;
}
double WheelStatistics::dq_mean() const { return dq_samples > 0 ? dq_sum / static_cast<double>(dq_samples) : 0.0; }

void RunStatistics::add(const model::TickOutput& out, double speed_mps) {
  ++ticks;
  monitor::DqProcessor::WheelValues dq_2m{};
  monitor::DqProcessor::WheelFlags has_2m{};
  processor_.update_tick(out, speed_mps, model::Vehicle::kTick_s, dq_2m, has_2m);
  for (unsigned i = 0; i < static_cast<unsigned>(model::kWheels); ++i) {
    if (!has_2m[i]) continue;
    WheelStatistics& s = wheel[i];
    s.dq_2m_max = s.has_dq_2m ? std::fmax(s.dq_2m_max, dq_2m[i]) : dq_2m[i];
    s.has_dq_2m = true;
  }
  for (int i = 0; i < model::kWheels; ++i) {
    const auto& w = out.wheel[static_cast<unsigned>(i)];
    WheelStatistics& s = wheel[static_cast<unsigned>(i)];
    if (w.lifted) {
      ++s.lift_ticks;
    } else {
      if (s.dq_samples == 0 || w.dq > s.dq_max) s.dq_max = w.dq;
      s.dq_sum += w.dq;
      s.dq_sum_sq += w.dq * w.dq;
      ++s.dq_samples;
    }
    if (w.unloading > s.unloading_max) s.unloading_max = w.unloading;
    if (w.flange_contact) ++s.flange_ticks;
  }
  for (double f : out.sum_y_N) sum_y_abs_max_N = std::fmax(sum_y_abs_max_N, std::fabs(f));
  if (out.status & model::kStatusModelReset) ++reset_ticks;
  if (out.status & model::kStatusInvalidInput) ++invalid_input_ticks;
  if (out.status & model::kStatusOutsideEnvelope) ++outside_envelope_ticks;
}

}  // namespace derail::tools
