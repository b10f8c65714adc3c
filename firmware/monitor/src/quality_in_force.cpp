#include "derail/monitor/quality_in_force.hpp"

namespace derail::monitor {

bool valid_quality_name(const QualityName& name) {
  std::size_t n = 0;
  while (n < kQualityNameBytes && name[n] != '\0') {
    if (name[n] <= ' ' || name[n] > '~') return false;
    ++n;
  }
  if (n == 0 || n == kQualityNameBytes) return false;  // empty, or no room for the NUL
  for (std::size_t i = n; i < kQualityNameBytes; ++i)
    if (name[i] != '\0') return false;
  return true;
}

int builtin_quality_code(const char* name) {
  if (name == nullptr) return -1;
  for (const TrackQualityCode c : {kQualityIdeal, kQualityGermanLow, kQualityGermanHigh}) {
    if (quality_name_equals(make_quality_name(builtin_quality_name(c)), name)) return c;
  }
  return -1;
}

QualityInForce::QualityInForce(const CurvingMap* map, const QualityName& configured)
    : map_(map), configured_name_(configured) {
  configured_name_.back() = '\0';  // a name is NUL-terminated within its bytes
  const char* name = configured_name_.data();
  if (map_ != nullptr) {
    const int held = map_->find_quality(name);
    if (held >= 0) {
      set(static_cast<TrackQualityCode>(held), true);
      return;
    }
  }
  const int builtin = builtin_quality_code(name);
  // Not held by the map: the envelope (never ideal). Without a map nothing is looked up, and a
  // measured class has no code to report.
  set(builtin >= 0 ? static_cast<TrackQualityCode>(builtin) : kQualityUnresolved, map_ == nullptr);
}

void QualityInForce::on_received(TrackQualityCode code) {
  from_bus_ = true;
  const bool held = valid_quality_code(code) && (map_ == nullptr || map_->holds(code));
  if (!held) ++not_held_frames_;
  set(code, held);
}

void QualityInForce::set(TrackQualityCode code, bool held) {
  code_ = code;
  not_held_ = !held;
  if (map_ == nullptr)
    pick_ = QualityPick::ideal();
  else
    pick_ = held ? map_->pick(code) : QualityPick::envelope();
}

const char* QualityInForce::name() const {
  if (map_ != nullptr && !not_held_) {
    if (code_ == kQualityIdeal) return builtin_quality_name(kQualityIdeal);
    for (std::size_t s = 0; s < map_->quality_count(); ++s)
      if (map_->quality_class(s).code == code_) return map_->quality_class(s).name.data();
  }
  if (!from_bus_ && code_ == kQualityUnresolved) return configured_name_.data();
  return builtin_quality_name(code_);
}

}  // namespace derail::monitor
