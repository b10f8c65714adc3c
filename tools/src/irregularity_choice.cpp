#include "derail/tools/irregularity_choice.hpp"

#include <fmt/format.h>

#include "derail/track/irregularity_csv.hpp"

namespace derail::tools {

IrregularityChoiceResult resolve_irregularity(const IrregularityChoice& choice) {
  IrregularityChoiceResult r;
  if (choice.name.empty()) {
    r.ok = true;
    return r;
  }
  track::TrackIrregularity track;
  if (const auto spectrum = track::parse_spectrum(choice.name)) {
    track::IrregularityResult g = track::TrackIrregularity::from_spectrum(*spectrum, choice.seed);
    if (!g.ok()) {
      r.error = fmt::format("--irregularity {}: {}", choice.name, track::status_name(g.status));
      return r;
    }
    track = std::move(g.track);
  } else if (choice.name.size() > 4 && choice.name.compare(choice.name.size() - 4, 4, ".csv") == 0) {
    track::IrregularityLoadResult l = track::load_irregularity_csv(choice.name);
    if (!l.ok) {
      r.error = fmt::format("--irregularity {}", l.error);
      return r;
    }
    track = std::move(l.track);
  } else {
    r.error = fmt::format("--irregularity '{}': expected german-low, german-high or a FILE.csv", choice.name);
    return r;
  }
  track.set_lead_in(choice.lead_in_m);
  r.track = std::make_shared<const track::TrackIrregularity>(std::move(track));
  r.ok = true;
  return r;
}

}  // namespace derail::tools
