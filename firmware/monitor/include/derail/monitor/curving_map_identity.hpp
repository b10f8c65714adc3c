#pragma once
// What a curving map was built from, as one hash: the map format version, every vehicle parameter
// (the creep law included), the map's grid and settings, and the model's own fingerprint (the same
// parameters on another version of the model give another hash). The builder writes it into the
// map; the monitor computes it for its configuration and refuses a map whose hash differs.
#include <cstddef>
#include <cstdint>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/curving_map_format.hpp"

namespace derail::monitor {

// Runs the model briefly (model_fingerprint: 40 ticks); no heap. The grid's hash alone, and a map's:
// its grid's and every track quality class it holds (code, name, source, seeds, statistics). The
// map's is what the builder writes and the monitor checks. `contact_table`: the vehicle's loaded
// table, as Vehicle's (null: the built-in one of its hash); the hash holds the table's hash only.
std::uint64_t curving_map_inputs_hash(const model::VehicleParams& params, const CurvingMapGrid& grid,
                                      const model::ContactGeometry* contact_table = nullptr);
std::uint64_t curving_map_inputs_hash(const model::VehicleParams& params, const CurvingMap& map,
                                      const model::ContactGeometry* contact_table = nullptr);

// A map read and checked for a monitor: the file's own status first (format, damage), then whether
// it was built for this vehicle and model (inputs hash) and for the track follower's transition.
struct MapAcceptance {
  FormatStatus status = FormatStatus::truncated;
  std::uint64_t map_inputs_hash = 0;       // what the map says it was built from
  std::uint64_t expected_inputs_hash = 0;  // what this configuration needs (0 if not reached)
  double map_transition_m = 0.0;
  std::uint64_t content_hash = 0;  // the header's content hash and the payload's own
  std::uint64_t payload_hash = 0;  // (differ when status is content_hash_mismatch)
  bool ok() const { return status == FormatStatus::ok; }
};
// On anything but ok, `map` is left empty.
MapAcceptance accept_curving_map(const std::uint8_t* bytes, std::size_t size, const model::VehicleParams& vehicle,
                                 double transition_m, CurvingMap& map,
                                 const model::ContactGeometry* contact_table = nullptr);

}  // namespace derail::monitor
