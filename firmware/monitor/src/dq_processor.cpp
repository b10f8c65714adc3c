#include "derail/monitor/dq_processor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace derail::monitor {

namespace {

// Window edges are sums of per-tick steps: 10 x 0.005 s may round to just under 0.05 s. Treat
// what is left below this (metres or seconds) as covered.
constexpr double kCoverEps = 1e-9;

bool valid_span(double x) { return std::isfinite(x) && x > 0.0; }

constexpr std::uint8_t bit(int wheel) { return static_cast<std::uint8_t>(1U << wheel); }

}  // namespace

const char* to_string(DqProcessing mode) {
  switch (mode) {
    case DqProcessing::sliding_mean_by_distance: return "sliding mean by distance";
    case DqProcessing::min_duration: return "minimum duration";
  }
  return "?";
}

DqProcessor::DqProcessor(const DqProcessorConfig& config) : config_(config) {
  const DqProcessorConfig defaults{};
  if (config_.mode != DqProcessing::sliding_mean_by_distance && config_.mode != DqProcessing::min_duration) {
    config_.mode = defaults.mode;
  }
  if (!valid_span(config_.window_m)) config_.window_m = defaults.window_m;
  if (!valid_span(config_.min_duration_s)) config_.min_duration_s = defaults.min_duration_s;
  reset();
}

void DqProcessor::Sample::merge(const Sample& o) {
  const double total = weight + o.weight;
  for (std::size_t i = 0; i < dq.size(); ++i) {
    dq[i] = mean ? (dq[i] * weight + o.dq[i] * o.weight) / total : std::min(dq[i], o.dq[i]);
  }
  weight = total;
}

void DqProcessor::reset() {
  ring_.clear();
  processed_.fill(0.0);
  has_value_.fill(false);
  lifted_in_window_.fill(false);
  window_lifted_mask_ = 0;
  covered_ = 0.0;
}

void DqProcessor::update(const WheelValues& dq, const WheelFlags& lifted, double distance_step_m, double dt_s) {
  const double step = config_.mode == DqProcessing::sliding_mean_by_distance ? std::fabs(distance_step_m) : dt_s;
  std::uint8_t lifted_now = 0;
  for (int w = 0; w < kWheels; ++w) {
    if (lifted[static_cast<std::size_t>(w)]) lifted_now = static_cast<std::uint8_t>(lifted_now | bit(w));
  }
  if (!valid_span(step)) {
    // Standstill (or no time): no sample has any weight. The values hold; a lift happening now
    // still shows, since the window cannot record it.
    for (int w = 0; w < kWheels; ++w) {
      lifted_in_window_[static_cast<std::size_t>(w)] = ((window_lifted_mask_ | lifted_now) & bit(w)) != 0;
    }
    return;
  }
  Sample s;
  s.mean = config_.mode == DqProcessing::sliding_mean_by_distance;
  s.weight = step;
  s.lifted_mask = lifted_now;
  s.valid_mask = 0;
  for (int w = 0; w < kWheels; ++w) {
    const auto i = static_cast<std::size_t>(w);
    s.dq[i] = dq[i];
    if ((lifted_now & bit(w)) == 0 && std::isfinite(dq[i]))
      s.valid_mask = static_cast<std::uint8_t>(s.valid_mask | bit(w));
  }
  const double span = s.mean ? config_.window_m : config_.min_duration_s;
  ring_.push_or_merge(s, span / static_cast<double>(kBinsPerWindow));
  evaluate();
}

// Recomputed from the ring every tick rather than kept as running sums: exact, no drift, and a
// bad sample cannot linger once it has left the window. Cost: the entries inside the window
// (about 4 at 350 km/h, at most kBinsPerWindow + 2) times 8 wheels.
void DqProcessor::evaluate() {
  const bool mean = config_.mode == DqProcessing::sliding_mean_by_distance;
  const double span = mean ? config_.window_m : config_.min_duration_s;
  WheelValues weighted_sum{};
  WheelValues valid_weight{};
  WheelValues minimum;
  minimum.fill(std::numeric_limits<double>::infinity());
  std::uint8_t lifted_mask = 0;
  double remaining = span;
  for (std::size_t k = 0; k < ring_.size() && remaining > kCoverEps; ++k) {
    const Sample& s = ring_.back(k);
    const double w = std::min(s.weight, remaining);  // the oldest sample only partly inside
    remaining -= w;
    lifted_mask = static_cast<std::uint8_t>(lifted_mask | s.lifted_mask);
    for (int wh = 0; wh < kWheels; ++wh) {
      if ((s.valid_mask & bit(wh)) == 0) continue;
      const auto i = static_cast<std::size_t>(wh);
      weighted_sum[i] += w * s.dq[i];
      valid_weight[i] += w;
      minimum[i] = std::min(minimum[i], s.dq[i]);
    }
  }
  covered_ = span - std::max(remaining, 0.0);
  window_lifted_mask_ = lifted_mask;
  for (int wh = 0; wh < kWheels; ++wh) {
    const auto i = static_cast<std::size_t>(wh);
    lifted_in_window_[i] = (lifted_mask & bit(wh)) != 0;
    has_value_[i] = valid_weight[i] > 0.0;
    if (!has_value_[i]) {
      processed_[i] = 0.0;
    } else if (mean) {
      processed_[i] = weighted_sum[i] / valid_weight[i];
    } else {
      // Not yet sustained for the whole duration: the part before counts as 0.
      const bool sustained = valid_weight[i] >= span - kCoverEps;
      processed_[i] = sustained ? minimum[i] : std::min(minimum[i], 0.0);
    }
  }
}

double DqProcessor::max_processed(int* wheel) const {
  int best = -1;
  double value = 0.0;
  for (int w = 0; w < kWheels; ++w) {
    const auto i = static_cast<std::size_t>(w);
    if (has_value_[i] && (best < 0 || processed_[i] > value)) {
      best = w;
      value = processed_[i];
    }
  }
  if (wheel != nullptr) *wheel = best;
  return value;
}

bool DqProcessor::any_lifted(int* wheel) const {
  for (int w = 0; w < kWheels; ++w) {
    if (lifted_in_window_[static_cast<std::size_t>(w)]) {
      if (wheel != nullptr) *wheel = w;
      return true;
    }
  }
  if (wheel != nullptr) *wheel = -1;
  return false;
}

std::optional<DqProcessing> DqProcessor::parse(std::string_view name) {
  if (name == "mean-2m" || name == "sliding-mean" || name == "sliding_mean_by_distance") {
    return DqProcessing::sliding_mean_by_distance;
  }
  if (name == "duration" || name == "min-duration" || name == "min_duration") return DqProcessing::min_duration;
  return std::nullopt;
}

std::string_view DqProcessor::validate(const DqProcessorConfig& config) {
  if (!valid_span(config.window_m)) return "window_m: must be finite and > 0";
  if (!valid_span(config.min_duration_s)) return "min_duration_s: must be finite and > 0";
  return {};
}

void DqProcessor::update_tick(const model::TickOutput& m, double speed_mps, double tick_s, WheelValues& dq_tick,
                              WheelFlags& has_value) {
  constexpr int kSamples = model::TickOutput::kSamplesPerTick;
  dq_tick = WheelValues{};
  has_value = WheelFlags{};
  for (int k = 0; k < kSamples; ++k) {
    const model::ForceSample& fs = m.sample[static_cast<unsigned>(k)];
    WheelValues dq{};
    WheelFlags lifted{};
    for (unsigned i = 0; i < static_cast<unsigned>(kWheels); ++i) {
      dq[i] = fs.wheel[i].dq;
      lifted[i] = fs.wheel[i].lifted;
    }
    update(dq, lifted, speed_mps * tick_s / kSamples, tick_s / kSamples);
    for (unsigned i = 0; i < static_cast<unsigned>(kWheels); ++i) {
      if (!has_value_[i]) continue;
      dq_tick[i] = has_value[i] ? std::fmax(dq_tick[i], processed_[i]) : processed_[i];
      has_value[i] = true;
    }
  }
}

}  // namespace derail::monitor
