#include "derail/monitor/track_quality.hpp"

namespace derail::monitor {

const char* builtin_quality_name(TrackQualityCode code) {
  switch (code) {
    case kQualityIdeal: return "ideal";
    case kQualityGermanLow: return "german-low";
    case kQualityGermanHigh: return "german-high";
    default: return nullptr;
  }
}

QualityName make_quality_name(const char* name) {
  QualityName n{};
  if (name == nullptr) return n;
  for (std::size_t i = 0; i + 1 < kQualityNameBytes && name[i] != '\0'; ++i) n[i] = name[i];
  return n;
}

bool quality_name_equals(const QualityName& stored, const char* name) {
  std::size_t i = 0;
  for (; i < kQualityNameBytes; ++i) {
    if (stored[i] != name[i]) return false;
    if (name[i] == '\0') return true;
  }
  return false;  // a name longer than a stored one can be
}

}  // namespace derail::monitor
