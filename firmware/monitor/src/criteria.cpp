#include "derail/monitor/criteria.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "derail/model/physical_constants.hpp"
#include "derail/monitor/nadal.hpp"

namespace derail::monitor {
namespace {

// Window edges are sums of per-sample steps: what is left below this counts as covered.
constexpr double kCoverEps = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(double x) { return std::isfinite(x); }
std::size_t idx(Criterion c) { return static_cast<std::size_t>(c); }
constexpr std::uint16_t bit16(int n) { return static_cast<std::uint16_t>(1U << n); }

// A channel of a "sustained" (minimum over a window) criterion.
struct Sustained {
  double min_value = kInf;
  double min_ratio = kInf;
  double covered = 0.0;
  void add(double value, double ratio, double weight) {
    min_value = std::min(min_value, value);
    min_ratio = std::min(min_ratio, ratio);
    covered += weight;
  }
  // Not sustained over the whole window: at most 0.
  double value(double span) const { return covered >= span - kCoverEps ? min_value : std::min(min_value, 0.0); }
  double ratio(double span) const { return covered >= span - kCoverEps ? min_ratio : std::min(min_ratio, 0.0); }
  bool any() const { return covered > 0.0; }
};

// A channel of a sliding mean by distance.
struct Mean {
  double sum = 0.0;
  double weight = 0.0;
  void add(double value, double w) {
    sum += w * value;
    weight += w;
  }
  bool any() const { return weight > 0.0; }
  double value() const { return sum / weight; }
};

// Keeps the channel with the highest ratio.
void consider(CriterionResult& r, int channel, int wheel, double value, double limit, double ratio) {
  if (!finite(ratio)) return;
  if (r.channel >= 0 && !(ratio > r.ratio)) return;
  r.channel = channel;
  r.wheel = wheel;
  r.value = value;
  r.limit = limit;
  r.ratio = ratio;
}

// The wheel an axle's net lateral force loads toward its flange: Y is positive toward the track
// centre line, and Sum Y = Y_R - Y_L, so a positive Sum Y is the right wheel's flange force.
int loaded_wheel(int axle, double sum_y) { return model::wheel_index(axle, sum_y > 0.0 ? 1 : 0); }

}  // namespace

std::string_view validate(const CriteriaConfig& c) {
  if (!finite(c.track_shift_alpha) || c.track_shift_alpha <= 0.0 || c.track_shift_alpha > 2.0)
    return "track_shift_alpha: must be > 0 and <= 2 (1 passenger, 0.85 freight)";
  if (!finite(c.flange_angle_deg) || c.flange_angle_deg <= 0.0 || c.flange_angle_deg >= 90.0)
    return "flange_angle_deg: must be > 0 and < 90";
  if (!finite(c.fra_friction) || c.fra_friction < 0.0 || !(nadal_limit(c.flange_angle_deg, c.fra_friction) > 0.0))
    return "fra_friction: must be >= 0 and leave a positive Nadal limit at flange_angle_deg";
  if (!finite(c.weinstock_friction) || c.weinstock_friction < 0.0 ||
      !(nadal_limit(c.flange_angle_deg, c.weinstock_friction) > 0.0))
    return "weinstock_friction: must be >= 0 and leave a positive Nadal limit at flange_angle_deg";
  if (!finite(c.duration_s) || c.duration_s <= 0.0 || c.duration_s > CriteriaEvaluator::kMaxDuration_s)
    return "duration_s: must be > 0 and <= 5 s";
  if (c.driver_level == AlertLevel::normal || static_cast<int>(c.driver_level) > 3)
    return "alert_level: must be caution, warning or critical";
  return {};
}

AlertReason alert_reason(Criterion c) {
  switch (c) {
    case Criterion::en14363_track_shift:
    case Criterion::fra_axle_lateral: return AlertReason::track_shift_force;
    case Criterion::fra_wheel_unloading: return AlertReason::wheel_unloading;
    default: return AlertReason::dq_now;
  }
}

bool shown_as_ratio(Criterion c) { return c == Criterion::en14363_track_shift; }

CriteriaEvaluator::CriteriaEvaluator(const CriteriaConfig& config, double static_wheel_load_N,
                                     ContactAngleSource contact_angle)
    : config_(config),
      contact_angle_(contact_angle != nullptr ? contact_angle : model_contact_angle),
      static_wheel_load_N_(static_wheel_load_N) {
  if (!validate(config_).empty()) config_ = CriteriaConfig{};
  static_axle_load_kN_ = 2.0 * static_wheel_load_N_ * 1e-3;
  track_shift_limit_kN_ = config_.track_shift_alpha * (10.0 + static_axle_load_kN_ / 3.0);
  fra_nadal_ = nadal_limit(config_.flange_angle_deg, config_.fra_friction);
  weinstock_limit_ = nadal_limit(config_.flange_angle_deg, config_.weinstock_friction) + config_.weinstock_friction;
  reset();
}

void CriteriaEvaluator::reset() {
  distance_.clear();
  duration_.clear();
  last_ = Derived{};
  last_.fra_limit.fill(fra_nadal_);
  last_.weinstock_limit.fill(weinstock_limit_);
  sample_ = CriteriaResult{};
  evaluate(sample_);
  tick_ = sample_;
}

double CriteriaEvaluator::nadal_of(const model::WheelOutput& wheel, double mu, double configured) const {
  double angle_rad = 0.0;
  if (!contact_angle_(wheel, angle_rad) || !finite(angle_rad) || !(angle_rad > 0.0) ||
      !(angle_rad < 0.5 * model::kPi)) {
    return configured;
  }
  const double n = nadal_limit(angle_rad * (180.0 / model::kPi), mu);
  return finite(n) && n > 0.0 ? n : configured;
}

CriteriaEvaluator::Derived CriteriaEvaluator::derive(const model::ForceSample& s) const {
  Derived d;
  const double q0 = static_wheel_load_N_;
  for (int w = 0; w < model::kWheels; ++w) {
    const auto u = static_cast<unsigned>(w);
    const model::WheelOutput& wo = s.wheel[u];
    d.unloading[u] = (q0 - wo.Q_N) / q0;
    if (wo.lifted) d.unloading[u] = std::max(d.unloading[u], 1.0);
    d.fra_limit[u] = nadal_of(wo, config_.fra_friction, fra_nadal_);
    if (!wo.lifted && wo.Q_N > 0.0 && finite(wo.Y_N)) {
      d.dq[u] = wo.Y_N / wo.Q_N;
      if (finite(d.dq[u])) d.valid = static_cast<std::uint16_t>(d.valid | bit16(w));
    }
  }
  for (int a = 0; a < model::kWheelsets; ++a) {
    const auto u = static_cast<unsigned>(a);
    d.sum_y_kN[u] = finite(s.sum_y_N[u]) ? s.sum_y_N[u] * 1e-3 : 0.0;
    const int l = model::wheel_index(a, 0), r = model::wheel_index(a, 1);
    const bool both = (d.valid & bit16(l)) != 0 && (d.valid & bit16(r)) != 0;
    // The flanging wheel: the one the rail pushes harder toward its flange (the larger Y/Q).
    const int flanging = d.dq[static_cast<unsigned>(r)] > d.dq[static_cast<unsigned>(l)] ? r : l;
    d.flanging_wheel[u] = flanging;
    const double mu = config_.weinstock_friction;
    d.weinstock_limit[u] = nadal_of(s.wheel[static_cast<unsigned>(flanging)], mu, weinstock_limit_ - mu) + mu;
    if (both) {
      d.weinstock_sum[u] = std::fabs(d.dq[static_cast<unsigned>(l)]) + std::fabs(d.dq[static_cast<unsigned>(r)]);
      d.valid = static_cast<std::uint16_t>(d.valid | bit16(12 + a));
    }
  }
  for (int t = 0; t < kTruckSides; ++t) {
    const int bogie = t / 2, side = t % 2;
    const model::WheelOutput& a = s.wheel[static_cast<unsigned>(model::wheel_index(2 * bogie, side))];
    const model::WheelOutput& b = s.wheel[static_cast<unsigned>(model::wheel_index(2 * bogie + 1, side))];
    const double q = std::max(a.Q_N, 0.0) + std::max(b.Q_N, 0.0);
    const double y = (a.lifted ? 0.0 : a.Y_N) + (b.lifted ? 0.0 : b.Y_N);
    if (q > 0.0 && finite(y)) {
      d.truck_side_lv[static_cast<unsigned>(t)] = y / q;
      d.valid = static_cast<std::uint16_t>(d.valid | bit16(8 + t));
    }
  }
  return d;
}

CriteriaEvaluator::DistanceEntry CriteriaEvaluator::entry_of(const Derived& d, double distance_m) {
  DistanceEntry e;
  e.distance_m = distance_m;
  e.valid = d.valid;
  e.dq_mean = d.dq;
  e.dq_min = d.dq;
  e.unloading_min = d.unloading;
  e.sum_y_mean_kN = d.sum_y_kN;
  e.weinstock_min = d.weinstock_sum;
  e.truck_side_min = d.truck_side_lv;
  for (std::size_t i = 0; i < e.fra_ratio_min.size(); ++i) e.fra_ratio_min[i] = d.dq[i] / d.fra_limit[i];
  for (std::size_t a = 0; a < e.weinstock_ratio_min.size(); ++a) {
    e.abs_sum_y_min_kN[a] = std::fabs(d.sum_y_kN[a]);
    e.weinstock_ratio_min[a] = d.weinstock_sum[a] / d.weinstock_limit[a];
  }
  return e;
}

namespace {

template <std::size_t N>
void merge_mean(std::array<double, N>& a, double wa, const std::array<double, N>& b, double wb) {
  for (std::size_t i = 0; i < N; ++i) a[i] = (a[i] * wa + b[i] * wb) / (wa + wb);
}

template <std::size_t N>
void merge_min(std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t i = 0; i < N; ++i) a[i] = std::min(a[i], b[i]);
}

}  // namespace

void CriteriaEvaluator::DistanceEntry::merge(const DistanceEntry& o) {
  merge_mean(dq_mean, distance_m, o.dq_mean, o.distance_m);
  merge_mean(sum_y_mean_kN, distance_m, o.sum_y_mean_kN, o.distance_m);
  merge_min(dq_min, o.dq_min);
  merge_min(fra_ratio_min, o.fra_ratio_min);
  merge_min(unloading_min, o.unloading_min);
  merge_min(abs_sum_y_min_kN, o.abs_sum_y_min_kN);
  merge_min(weinstock_min, o.weinstock_min);
  merge_min(weinstock_ratio_min, o.weinstock_ratio_min);
  merge_min(truck_side_min, o.truck_side_min);
  distance_m += o.distance_m;
}

void CriteriaEvaluator::DurationEntry::merge(const DurationEntry& o) {
  merge_min(dq_min, o.dq_min);
  duration_s += o.duration_s;
}

const CriteriaResult& CriteriaEvaluator::add_sample(const model::ForceSample& s, double distance_m, double duration_s) {
  const double dist = finite(distance_m) ? std::fabs(distance_m) : 0.0;
  last_ = derive(s);
  if (dist > 0.0)
    distance_.push_or_merge(entry_of(last_, dist), kEn14363Window_m / static_cast<double>(kBinsPerWindow));
  if (finite(duration_s) && duration_s > 0.0) {
    DurationEntry t;
    t.duration_s = duration_s;
    t.dq_min = last_.dq;
    t.valid = static_cast<std::uint8_t>(last_.valid & 0xFF);
    duration_.push_or_merge(t, config_.duration_s / static_cast<double>(kBinsPerWindow));
  }
  sample_ = CriteriaResult{};
  evaluate(sample_);
  return sample_;
}

const CriteriaResult& CriteriaEvaluator::update(const model::TickOutput& tick, double distance_step_m, double dt_s) {
  constexpr int n = model::TickOutput::kSamplesPerTick;
  const double share = 1.0 / n;
  for (int k = 0; k < n; ++k) {
    const CriteriaResult& r = add_sample(tick.sample[static_cast<unsigned>(k)], distance_step_m * share, dt_s * share);
    if (k == 0) {
      tick_ = r;
      continue;
    }
    for (std::size_t c = 0; c < kCriterionCount; ++c) {
      const CriterionResult& now = r.of[c];
      if (now.channel >= 0 && (tick_.of[c].channel < 0 || now.ratio > tick_.of[c].ratio)) tick_.of[c] = now;
    }
    tick_.exceeded_bits = static_cast<std::uint8_t>(tick_.exceeded_bits | r.exceeded_bits);
    tick_.wheel_nadal_min = r.wheel_nadal_min;
    tick_.weinstock_limit_min = r.weinstock_limit_min;
  }
  return tick_;
}

namespace {

constexpr auto W = static_cast<unsigned>(model::kWheels);
constexpr auto A = static_cast<unsigned>(model::kWheelsets);
constexpr auto T = static_cast<unsigned>(kTruckSides);

using Results = std::array<CriterionResult, kCriterionCount>;

// The entries of a ring that fall inside a window of this span, newest first, each with the part of
// its span inside the window.
template <class Ring, class Add>
void over_window(const Ring& ring, double span, Add add) {
  double remaining = span;
  for (std::size_t k = 0; k < ring.size() && remaining > kCoverEps; ++k) {
    const auto& s = ring.back(k);
    const double w = std::min(s.span(), remaining);
    remaining -= w;
    add(s, w);
  }
}

// A criterion without any channel of value reports its nominal limit and nothing else.
void nominal_limits(CriteriaResult& out) {
  auto& of = out.of;
  of[idx(Criterion::en14363_wheel_dq)].limit = kDqCriterionLimit;
  of[idx(Criterion::en14363_track_shift)].limit = out.track_shift_limit_kN;
  of[idx(Criterion::japanese_duration)].limit = kDqCriterionLimit;
  of[idx(Criterion::fra_wheel_lv)].limit = out.wheel_nadal_min;
  of[idx(Criterion::fra_truck_side_lv)].limit = kFraTruckSideLimit;
  of[idx(Criterion::fra_axle_lateral)].limit = kFraAxleLateralLimit;
  of[idx(Criterion::fra_wheel_unloading)].limit = kFraUnloadingLimit;
  of[idx(Criterion::weinstock_axle_sum)].limit = out.weinstock_limit_min;
}

void mark_exceeded(CriteriaResult& out) {
  for (const Criterion c : kCriteria) {
    CriterionResult& x = out.of[idx(c)];
    x.exceeded = x.channel >= 0 && x.ratio >= 1.0;
    if (x.exceeded) out.exceeded_bits = static_cast<std::uint8_t>(out.exceeded_bits | criterion_bit(c));
  }
}

}  // namespace

// The channels of every criterion over its window.
struct CriteriaEvaluator::Windows {
  // EN 14363: 2 m means by distance.
  std::array<Mean, W> en_dq{};
  std::array<Mean, A> en_sum_y{};
  // FRA and Weinstock: sustained over 5 ft of travel.
  std::array<Sustained, W> fra_wheel{}, fra_unload{};
  std::array<Sustained, T> fra_side{};
  std::array<Sustained, A> fra_axle{}, weinstock{};
  // Japanese practice: sustained over duration_s of time.
  std::array<Sustained, W> duration{};

  void add_en14363(const DistanceEntry& s, double w);
  void add_fra(const DistanceEntry& s, double w, double p0_kN);
  void add_duration(const DurationEntry& s, double w);
  void worst_of_wheels(Results& of, const Derived& last, double duration_s) const;
  void worst_of_axles(Results& of, const Derived& last, double track_shift_limit_kN) const;
  void worst_of_sides(Results& of) const;
};

void CriteriaEvaluator::Windows::add_en14363(const DistanceEntry& s, double w) {
  for (unsigned i = 0; i < W; ++i)
    if ((s.valid & bit16(static_cast<int>(i))) != 0) en_dq[i].add(s.dq_mean[i], w);
  for (unsigned a = 0; a < A; ++a) en_sum_y[a].add(s.sum_y_mean_kN[a], w);
}

void CriteriaEvaluator::Windows::add_fra(const DistanceEntry& s, double w, double p0_kN) {
  for (unsigned i = 0; i < W; ++i) {
    if ((s.valid & bit16(static_cast<int>(i))) != 0) fra_wheel[i].add(s.dq_min[i], s.fra_ratio_min[i], w);
    fra_unload[i].add(s.unloading_min[i], s.unloading_min[i] / kFraUnloadingLimit, w);
  }
  for (unsigned t = 0; t < T; ++t)
    if ((s.valid & bit16(8 + static_cast<int>(t))) != 0)
      fra_side[t].add(s.truck_side_min[t], s.truck_side_min[t] / kFraTruckSideLimit, w);
  for (unsigned a = 0; a < A; ++a) {
    const double lateral = s.abs_sum_y_min_kN[a] / p0_kN;
    fra_axle[a].add(lateral, lateral / kFraAxleLateralLimit, w);
    if ((s.valid & bit16(12 + static_cast<int>(a))) != 0)
      weinstock[a].add(s.weinstock_min[a], s.weinstock_ratio_min[a], w);
  }
}

void CriteriaEvaluator::Windows::add_duration(const DurationEntry& s, double w) {
  for (unsigned i = 0; i < W; ++i)
    if ((s.valid & (1U << i)) != 0) duration[i].add(s.dq_min[i], s.dq_min[i] / kDqCriterionLimit, w);
}

void CriteriaEvaluator::Windows::worst_of_wheels(Results& of, const Derived& last, double duration_s) const {
  for (unsigned i = 0; i < W; ++i) {
    const int wheel = static_cast<int>(i);
    if (en_dq[i].any()) {
      const double v = en_dq[i].value();
      consider(of[idx(Criterion::en14363_wheel_dq)], wheel, wheel, v, kDqCriterionLimit, v / kDqCriterionLimit);
    }
    if (duration[i].any()) {
      const double span = duration_s;
      consider(of[idx(Criterion::japanese_duration)], wheel, wheel, duration[i].value(span), kDqCriterionLimit,
               duration[i].ratio(span));
    }
    if (fra_wheel[i].any()) {
      consider(of[idx(Criterion::fra_wheel_lv)], wheel, wheel, fra_wheel[i].value(kFraWindow_m), last.fra_limit[i],
               fra_wheel[i].ratio(kFraWindow_m));
    }
    if (fra_unload[i].any()) {
      consider(of[idx(Criterion::fra_wheel_unloading)], wheel, wheel, fra_unload[i].value(kFraWindow_m),
               kFraUnloadingLimit, fra_unload[i].ratio(kFraWindow_m));
    }
  }
}

void CriteriaEvaluator::Windows::worst_of_axles(Results& of, const Derived& last, double track_shift_limit_kN) const {
  for (unsigned a = 0; a < A; ++a) {
    const int axle = static_cast<int>(a);
    if (en_sum_y[a].any()) {
      const double mean = en_sum_y[a].value();
      const double v = std::fabs(mean);
      consider(of[idx(Criterion::en14363_track_shift)], axle, loaded_wheel(axle, mean), v, track_shift_limit_kN,
               v / track_shift_limit_kN);
    }
    if (fra_axle[a].any()) {
      consider(of[idx(Criterion::fra_axle_lateral)], axle, loaded_wheel(axle, last.sum_y_kN[a]),
               fra_axle[a].value(kFraWindow_m), kFraAxleLateralLimit, fra_axle[a].ratio(kFraWindow_m));
    }
    if (weinstock[a].any()) {
      consider(of[idx(Criterion::weinstock_axle_sum)], axle, last.flanging_wheel[a], weinstock[a].value(kFraWindow_m),
               last.weinstock_limit[a], weinstock[a].ratio(kFraWindow_m));
    }
  }
}

void CriteriaEvaluator::Windows::worst_of_sides(Results& of) const {
  for (unsigned t = 0; t < T; ++t) {
    const int side = static_cast<int>(t);
    if (fra_side[t].any()) {
      consider(of[idx(Criterion::fra_truck_side_lv)], side, model::wheel_index(2 * (side / 2), side % 2),
               fra_side[t].value(kFraWindow_m), kFraTruckSideLimit, fra_side[t].ratio(kFraWindow_m));
    }
  }
}

void CriteriaEvaluator::evaluate(CriteriaResult& r) const {
  Windows win;
  over_window(distance_, kEn14363Window_m, [&win](const DistanceEntry& s, double w) { win.add_en14363(s, w); });
  const double p0_kN = static_axle_load_kN_;
  over_window(distance_, kFraWindow_m, [&win, p0_kN](const DistanceEntry& s, double w) { win.add_fra(s, w, p0_kN); });
  over_window(duration_, config_.duration_s, [&win](const DurationEntry& s, double w) { win.add_duration(s, w); });

  CriteriaResult out;
  out.track_shift_limit_kN = track_shift_limit_kN_;
  out.wheel_nadal_min = *std::min_element(last_.fra_limit.begin(), last_.fra_limit.end());
  out.weinstock_limit_min = *std::min_element(last_.weinstock_limit.begin(), last_.weinstock_limit.end());
  nominal_limits(out);
  win.worst_of_wheels(out.of, last_, config_.duration_s);
  win.worst_of_axles(out.of, last_, track_shift_limit_kN_);
  win.worst_of_sides(out.of);
  mark_exceeded(out);
  r = out;
}

}  // namespace derail::monitor
