#include "derail/monitor/channel_check.hpp"

namespace derail::monitor {
namespace {

// Input kinds and presence, so that a sample and a refusal, or two samples with other parts
// present, never fold alike.
constexpr std::uint8_t kSample = 0x53;
constexpr std::uint8_t kRefused = 0x52;

void add_flag(model::Fnv1a& h, bool b) { h.add_byte(b ? 1 : 0); }
void add_int(model::Fnv1a& h, long long v) { h.add_u64(static_cast<std::uint64_t>(v)); }

void add_alert(model::Fnv1a& h, const AlertOutput& a) {
  h.add_byte(static_cast<std::uint8_t>(a.level));
  h.add_byte(static_cast<std::uint8_t>(a.reason));
  h.add(a.value);
  add_int(h, a.wheel);
  h.add(a.dq_limit_in_force);
  add_flag(h, a.time_to_limit_s.has_value());
  h.add(a.time_to_limit_s.value_or(0.0));
}

void add_criteria(model::Fnv1a& h, const CriteriaResult& c) {
  for (const CriterionResult& r : c.of) {
    h.add(r.value);
    h.add(r.limit);
    add_int(h, r.channel);
    add_int(h, r.wheel);
    add_flag(h, r.exceeded);
  }
  h.add_byte(c.exceeded_bits);
  h.add(c.wheel_nadal_min);
  h.add(c.weinstock_limit_min);
  h.add(c.track_shift_limit_kN);
}

}  // namespace

void InputDigest::add(const InputSample& s) {
  hash_.add_byte(kSample);
  add_flag(hash_, s.motion.has_value());
  if (s.motion) {
    hash_.add(s.motion->speed_mps);
    hash_.add(s.motion->accel_mps2);
    add_flag(hash_, s.motion->valid);
  }
  add_flag(hash_, s.geometry.has_value());
  if (s.geometry) {
    hash_.add(s.geometry->curvature_per_m);
    hash_.add(s.geometry->cant_m);
    add_flag(hash_, s.geometry->valid);
  }
  add_flag(hash_, s.preview.has_value());
  if (s.preview) {
    hash_.add(s.preview->distance_m);
    hash_.add(s.preview->curvature_per_m);
    hash_.add(s.preview->cant_m);
  }
  add_flag(hash_, s.quality.has_value());
  if (s.quality) hash_.add_byte(*s.quality);
  ++count_;
}

void InputDigest::add_refused() {
  hash_.add_byte(kRefused);
  ++count_;
}

std::uint32_t report_hash(const TickReport& r) {
  model::Fnv1a h;
  add_int(h, r.time_ns);
  h.add(r.speed_mps);
  h.add(r.distance_m);
  h.add(r.dq_processed_max);
  add_int(h, r.dq_wheel);
  h.add(r.unloading_max);
  add_alert(h, r.alert);
  add_flag(h, r.predicted_valid);
  h.add(r.predicted_dq);
  h.add(r.safe_speed_kmh);
  h.add_byte(static_cast<std::uint8_t>(r.safe_speed_source));
  h.add_byte(r.quality);
  add_criteria(h, r.criteria);
  for (double dq : r.wheel_dq) h.add(dq);
  for (double y : r.wheelset_sum_y_N) h.add(y);
  h.add_u64(r.model_status);
  return InputDigest::fold32(h.h);
}

std::uint32_t state_hash(const model::Vehicle& vehicle) {
  model::Fnv1a h;
  const model::StateVector& q = vehicle.state().q;
  for (Eigen::Index i = 0; i < q.size(); ++i) h.add(q[i]);
  return InputDigest::fold32(h.h);
}

ChannelCheck make_check(std::uint32_t tick, const InputDigest& inputs, const TickReport& report,
                        const model::Vehicle& vehicle) {
  return ChannelCheck{.tick = tick,
                      .input_count = inputs.count(),
                      .previous_input_count = inputs.previous_count(),
                      .inputs_digest = inputs.value(),
                      .report_hash = report_hash(report),
                      .state_hash = state_hash(vehicle)};
}

}  // namespace derail::monitor
