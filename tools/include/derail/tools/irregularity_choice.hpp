#pragma once
// The command line's --irregularity NAME|FILE.csv [--seed N], and feeding it to the model.
#include <cstdint>
#include <memory>
#include <string>

#include "derail/model/track_input.hpp"
#include "derail/track/track_irregularity.hpp"

namespace derail::tools {

struct IrregularityChoice {
  std::string name;          // "" none; "german-low", "german-high"; or a FILE.csv of measured geometry
  std::uint64_t seed = 1;    // for the generated spectra
  double lead_in_m = 100.0;  // ramps the irregularity in from perfect track (no step at t = 0)
};

struct IrregularityChoiceResult {
  bool ok = false;
  std::shared_ptr<const track::TrackIrregularity> track;  // null: no irregularity
  std::string error;
};

IrregularityChoiceResult resolve_irregularity(const IrregularityChoice& choice);

}  // namespace derail::tools
