#pragma once
// Y/Q processing of the 8 wheels before the alert comparison (docs/criteria.md, "How the standards
// process Y/Q"). Allocation-free and exception-free: one update() per 200 Hz tick.
//
// sliding_mean_by_distance (EN 14363 style): the mean of each wheel's Y/Q over the last window_m
// of distance travelled, each tick's sample weighted by the distance covered in that tick (the
// oldest sample only by the part of it still inside the window). A 1-tick spike of height h is
// therefore diluted to h * (distance per tick) / window_m. The monitor updates it at each of the
// model's force samples (two a tick, so that the mean is evaluated at least every 0.5 m up to the
// 650 km/h envelope, as EN 14363 asks); a "tick" below is one such update. The history is a
// binned ring (sample_ring.hpp): an update spanning window / 120 or more (16.7 mm of a 2 m
// window, 24 km/h at two updates a tick) is one entry, exactly; slower updates share entries of
// about that span (their mean, or their minimum), so the window is covered at any speed with
// the oldest entry weighted by its part inside it as a whole. An update whose validity (valid or
// lifted wheels) differs starts a new entry; window_covered() says how much of the window the
// history holds. At standstill (no distance this update) nothing is recorded and the last
// processed value holds.
//
// min_duration (Japanese practice): a value counts only once sustained. The processed value is the
// minimum of the raw Y/Q over the last min_duration_s of time, so a spike shorter than the duration
// never reaches its height. Until a wheel has valid samples covering the whole duration (after
// reset, or after a lift) its value has not been sustained: the minimum also includes 0.
//
// A lifted wheel (Q <= 0) has no Y/Q: its samples are left out of the mean / minimum and instead
// set lifted_in_window() while they are inside the window. A wheel whose window holds no valid
// sample has has_value() false and processed() 0. A non-finite raw Y/Q of a wheel that is not
// lifted is left out the same way (the model's status flags report that fault).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "derail/model/tick_output.hpp"
#include "derail/model/wheel_index.hpp"
#include "derail/monitor/sample_ring.hpp"

namespace derail::monitor {

enum class DqProcessing : std::uint8_t { sliding_mean_by_distance = 0, min_duration = 1 };

const char* to_string(DqProcessing mode);

struct DqProcessorConfig {
  DqProcessing mode = DqProcessing::sliding_mean_by_distance;
  double window_m = 2.0;         // sliding_mean_by_distance
  double min_duration_s = 0.05;  // min_duration: 10 ticks at 5 ms
};

class DqProcessor {
 public:
  static constexpr int kWheels = model::kWheels;
  static constexpr std::size_t kCapacitySamples = kBinnedWindowCapacity;
  using WheelValues = std::array<double, kWheels>;
  using WheelFlags = std::array<bool, kWheels>;

  // Invalid config values (see validate()) are replaced by the defaults: no exceptions here.
  explicit DqProcessor(const DqProcessorConfig& config = {});

  // Forget all history: processed() 0, no lift, no value.
  void reset();

  // One tick: raw Y/Q and lift flag per wheel, distance travelled in this tick (its magnitude
  // counts, so running backwards fills the window too; non-finite = 0) and the tick's duration.
  void update(const WheelValues& dq, const WheelFlags& lifted, double distance_step_m, double dt_s);

  // One model tick as the monitor processes it: an update at each of the tick's force samples
  // (EN 14363 evaluates the means at least every 0.5 m), each covering its share of the tick's
  // distance at this speed. Per wheel, the largest processed value of the samples goes into
  // dq_tick, and has_value says whether the wheel had one.
  void update_tick(const model::TickOutput& m, double speed_mps, double tick_s, WheelValues& dq_tick,
                   WheelFlags& has_value);

  const WheelValues& processed() const { return processed_; }
  const WheelFlags& has_value() const { return has_value_; }
  const WheelFlags& lifted_in_window() const { return lifted_in_window_; }

  // Largest processed Y/Q over the wheels that have a value; its wheel (or -1 and 0 if none).
  double max_processed(int* wheel) const;
  // Whether any wheel was lifted within the window; the first such wheel (or -1).
  bool any_lifted(int* wheel) const;

  // How much of the window the history covers: metres (mean) or seconds (duration). Less than
  // the configured window after reset and when truncated at very low speed.
  double window_covered() const { return covered_; }
  const DqProcessorConfig& config() const { return config_; }

  // "mean-2m", "sliding-mean", "sliding_mean_by_distance" / "duration", "min-duration",
  // "min_duration".
  static std::optional<DqProcessing> parse(std::string_view name);
  // Empty if valid, else "key: reason" (for the configuration loader).
  static std::string_view validate(const DqProcessorConfig& config);

 private:
  // One entry: one update, or several merged (the mean of their Y/Q by weight, or its minimum).
  struct Sample {
    WheelValues dq{};
    double weight = 0.0;           // metres (mean) or seconds (duration) this entry stands for
    std::uint8_t valid_mask = 0;   // wheels with a Y/Q in this entry
    std::uint8_t lifted_mask = 0;  // wheels lifted in this entry
    bool mean = true;              // how dq merges
    double span() const { return weight; }
    bool can_merge(const Sample& o) const { return o.valid_mask == valid_mask && o.lifted_mask == lifted_mask; }
    void merge(const Sample& o);
  };
  static_assert(kWheels <= 8, "wheel masks are 8 bits");

  void evaluate();

  DqProcessorConfig config_;
  SampleRing<Sample, kCapacitySamples> ring_;
  WheelValues processed_{};
  WheelFlags has_value_{};
  WheelFlags lifted_in_window_{};
  std::uint8_t window_lifted_mask_ = 0;  // lifts recorded in the window at the last evaluation
  double covered_ = 0.0;
};

}  // namespace derail::monitor
