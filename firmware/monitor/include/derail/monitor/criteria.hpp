#pragma once
// The derailment criteria of the standards, evaluated side by side on every force sample of the
// model (two a tick, model::TickOutput::sample: at most 0.45 m apart up to the 650 km/h envelope,
// so EN 14363's "every 0.5 m" holds), each with its own quantity, processing and limit
// (docs/criteria.md, "Every criterion at once"):
//
//   criterion            quantity per sample                  processing                      limit
//   en14363_wheel_dq     Y/Q per wheel                        mean over the last 2 m          0.8
//   en14363_track_shift  Sum Y per axle, kN                   |mean over the last 2 m|        alpha (10 + P0/3) kN
//   japanese_duration    Y/Q per wheel                        sustained over duration_s       0.8
//   fra_wheel_lv         L/V per wheel                        sustained over 5 ft (1.524 m)   Nadal(flange angle,
//   mu_FRA) fra_truck_side_lv    Sum L / Sum V of one side of a bogie sustained over 5 ft             0.6
//   fra_axle_lateral     |Sum Y| / P0 per axle                sustained over 5 ft             0.5
//   fra_wheel_unloading  (Q0 - Q) / Q0 per wheel              sustained over 5 ft             0.9 (Q at 10 % of Q0)
//   weinstock_axle_sum   |L/V| left + |L/V| right per axle    sustained over 5 ft             Nadal(flanging wheel) +
//   mu_W
//
// P0 is the static axle load. "Sustained over a window" (FRA's "for 5 ft", the Japanese duration)
// means exceeded throughout the window: the minimum over it; until valid samples cover the whole
// window the value has not been sustained and counts as at most 0. A mean by distance weights each
// sample by the distance it stands for (the oldest only by its part inside the window). The
// windows are binned rings (sample_ring.hpp): a sample spanning 1/120 of the window or more (16.7
// mm of 2 m: 24 km/h) is an entry of its own; slower samples share entries of about that span
// (their means by distance, their minima), so the windows are covered at any speed, the oldest
// entry weighted as a whole. At standstill nothing is added and the values hold. A
// lifted wheel has no Y/Q: its samples are left out of the Y/Q criteria (a lift is critical of its
// own) and its unloading is 1. Nadal limits follow the live contact angle once the model gives one
// (contact_angle_hook.hpp), else the configured flange angle. The worst channel of a criterion is
// the one with the highest value / limit; exceeded when that ratio is >= 1. Per tick the result is
// the worst of the evaluations after each of its samples. No heap, no exceptions.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "derail/model/tick_output.hpp"
#include "derail/model/wheel_index.hpp"
#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/contact_angle_hook.hpp"
#include "derail/monitor/criterion.hpp"
#include "derail/monitor/sample_ring.hpp"

namespace derail::monitor {

// The standards' windows and fixed limits.
inline constexpr double kEn14363Window_m = 2.0;
inline constexpr double kFraWindow_m = 1.524;     // 5 ft
inline constexpr double kDqCriterionLimit = 0.8;  // EN 14363 and the Japanese duration rule
inline constexpr double kFraTruckSideLimit = 0.6;
inline constexpr double kFraAxleLateralLimit = 0.5;
inline constexpr double kFraUnloadingLimit = 0.9;
inline constexpr int kTruckSides = 4;  // bogie * 2 + side

struct CriteriaConfig {
  double track_shift_alpha = 1.0;  // Prud'homme's alpha: 1 passenger vehicles, 0.85 freight
  double flange_angle_deg = 70.0;  // Nadal of FRA and Weinstock while the model gives no contact angle
  double fra_friction = 0.5;       // FRA: Nadal with mu 0.5
  double weinstock_friction = 0.5;
  double duration_s = 0.05;  // Japanese practice: how long Y/Q must stay above the limit
  // The criteria that raise the alert when exceeded (criterion_bit() of each), at driver_level.
  std::uint8_t drivers = criterion_bit(Criterion::en14363_track_shift);
  AlertLevel driver_level = AlertLevel::warning;
};

// Empty if valid, else "key: reason" (for the configuration loader).
std::string_view validate(const CriteriaConfig& config);

// The alert reason of a criterion that drives the alert: Y/Q now for the Y/Q and L/V criteria,
// track-shift force for the axle's lateral force, wheel unloading for the unloading.
AlertReason alert_reason(Criterion criterion);
// Whether its value is shown as such as the alert's value (DA_Dq), or as value / limit (the
// track-shift force, in kN, would not fit a Y/Q signal).
bool shown_as_ratio(Criterion criterion);

struct CriterionResult {
  double value = 0.0;  // the worst channel's processed value (the criterion's unit)
  double limit = 0.0;  // that channel's limit
  double ratio = 0.0;  // value / limit; >= 1 exceeded
  int channel = -1;    // wheel 0..7, axle 0..3 or bogie side 0..3 (2 bogie + side); -1 none
  int wheel = -1;      // the wheel it concerns (an axle's or side's flange-loaded wheel); -1 none
  bool exceeded = false;
};

struct CriteriaResult {
  std::array<CriterionResult, kCriterionCount> of{};
  std::uint8_t exceeded_bits = 0;
  double wheel_nadal_min = 0.0;      // lowest FRA single-wheel limit of the last sample
  double weinstock_limit_min = 0.0;  // lowest Weinstock limit of the last sample
  double track_shift_limit_kN = 0.0;
  const CriterionResult& operator[](Criterion c) const { return of[static_cast<std::size_t>(c)]; }
};

class CriteriaEvaluator {
 public:
  static constexpr std::size_t kDistanceCapacity = kBinnedWindowCapacity;
  static constexpr std::size_t kDurationCapacity = kBinnedWindowCapacity;
  static constexpr double kMaxDuration_s = 5.0;  // validate(): the Japanese duration at most

  // static_wheel_load_N: Q0 of the vehicle (P0 = 2 Q0). Invalid config values are replaced by
  // the defaults (validate() at start-up): no exceptions here.
  CriteriaEvaluator(const CriteriaConfig& config, double static_wheel_load_N,
                    ContactAngleSource contact_angle = model_contact_angle);

  void reset();
  // One tick: every force sample of the tick, each standing for its share of the distance
  // travelled (magnitude; non-finite = 0) and of dt. Returns the worst over the tick's samples.
  const CriteriaResult& update(const model::TickOutput& tick, double distance_step_m, double dt_s);
  // One sample, then the evaluation after it (update() is this per sample).
  const CriteriaResult& add_sample(const model::ForceSample& sample, double distance_m, double duration_s);

  const CriteriaResult& result() const { return tick_; }
  const CriteriaConfig& config() const { return config_; }
  double track_shift_limit_kN() const { return track_shift_limit_kN_; }
  double fra_nadal_limit() const { return fra_nadal_; }        // at the configured flange angle
  double weinstock_limit() const { return weinstock_limit_; }  // at the configured flange angle

 private:
  // What one sample gives every criterion, also kept for the newest sample alone (the limits in
  // force, the flanging wheels).
  struct Derived {
    std::array<double, model::kWheels> dq{};
    std::array<double, model::kWheels> fra_limit{};
    std::array<double, model::kWheels> unloading{};
    std::array<double, model::kWheelsets> sum_y_kN{};
    std::array<double, model::kWheelsets> weinstock_sum{};
    std::array<double, model::kWheelsets> weinstock_limit{};
    std::array<int, model::kWheelsets> flanging_wheel{};
    std::array<double, kTruckSides> truck_side_lv{};
    std::uint16_t valid = 0;  // bit w: dq of wheel w; bit 8 + t: truck side t; bit 12 + a: Weinstock of axle a
  };
  // An entry of the distance windows: one sample or several merged. Means by distance for EN
  // 14363, minima for the sustained criteria; a ratio to a fixed limit is the minimum's ratio (the
  // division is monotonic), so only the ratios to a varying limit are kept apart.
  struct DistanceEntry {
    double distance_m = 0.0;
    std::array<double, model::kWheels> dq_mean{};
    std::array<double, model::kWheels> dq_min{};
    std::array<double, model::kWheels> fra_ratio_min{};
    std::array<double, model::kWheels> unloading_min{};
    std::array<double, model::kWheelsets> sum_y_mean_kN{};
    std::array<double, model::kWheelsets> abs_sum_y_min_kN{};
    std::array<double, model::kWheelsets> weinstock_min{};
    std::array<double, model::kWheelsets> weinstock_ratio_min{};
    std::array<double, kTruckSides> truck_side_min{};
    std::uint16_t valid = 0;
    double span() const { return distance_m; }
    bool can_merge(const DistanceEntry& o) const { return o.valid == valid; }
    void merge(const DistanceEntry& o);
  };
  struct DurationEntry {
    double duration_s = 0.0;
    std::array<double, model::kWheels> dq_min{};
    std::uint8_t valid = 0;
    double span() const { return duration_s; }
    bool can_merge(const DurationEntry& o) const { return o.valid == valid; }
    void merge(const DurationEntry& o);
  };

  Derived derive(const model::ForceSample& s) const;
  static DistanceEntry entry_of(const Derived& d, double distance_m);
  struct Windows;  // evaluate()'s channels over the windows (criteria.cpp)
  void evaluate(CriteriaResult& r) const;
  double nadal_of(const model::WheelOutput& wheel, double mu, double configured) const;

  CriteriaConfig config_;
  ContactAngleSource contact_angle_;
  double static_wheel_load_N_;
  double static_axle_load_kN_;
  double track_shift_limit_kN_;
  double fra_nadal_;
  double weinstock_limit_;
  SampleRing<DistanceEntry, kDistanceCapacity> distance_;
  SampleRing<DurationEntry, kDurationCapacity> duration_;
  Derived last_{};  // the newest sample (also at standstill, for the limits in force)
  CriteriaResult sample_{};
  CriteriaResult tick_{};
};

}  // namespace derail::monitor
