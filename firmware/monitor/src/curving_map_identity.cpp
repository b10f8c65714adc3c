#include "derail/monitor/curving_map_identity.hpp"

#include "derail/model/fnv1a.hpp"
#include "derail/model/model_fingerprint.hpp"
#include "derail/model/vehicle_params_hash.hpp"
#include "derail/monitor/curving_map_format.hpp"

namespace derail::monitor {

namespace {

// Each field of a class definition into the hash (integers widened to 64 bits).
struct FieldHasher {
  model::Fnv1a& h;
  void u8(std::uint8_t v) { h.add_u64(v); }
  void u32(std::uint32_t v) { h.add_u64(v); }
  void u64(std::uint64_t v) { h.add_u64(v); }
  void f64(double v) { h.add(v); }
};

void hash_quality_classes(model::Fnv1a& h, const CurvingMap& map) {
  FieldHasher fields{h};
  h.add_u64(map.quality_count());
  for (std::size_t q = 0; q < map.quality_count(); ++q) {
    visit_fields(map.quality_class(q), fields);
  }
}

}  // namespace

std::uint64_t curving_map_inputs_hash(const model::VehicleParams& params, const CurvingMap& map,
                                      const model::ContactGeometry* contact_table) {
  model::Fnv1a h;
  h.add_u64(curving_map_inputs_hash(params, map.grid(), contact_table));
  hash_quality_classes(h, map);
  return h.h;
}

std::uint64_t curving_map_inputs_hash(const model::VehicleParams& params, const CurvingMapGrid& grid,
                                      const model::ContactGeometry* contact_table) {
  model::Fnv1a h;
  h.add_u64(kCurvingMapFormatVersion);
  model::hash_vehicle_params(h, params);
  h.add_u64(grid.curvature_per_m.size());
  for (double k : grid.curvature_per_m) h.add(k);
  h.add_u64(grid.unbalanced_mps2.size());
  for (double a : grid.unbalanced_mps2) h.add(a);
  for (double CurvingMapGrid::*s : kCurvingMapGridSettings) h.add(grid.*s);
  h.add_u64(model::model_fingerprint(params, contact_table));
  return h.h;
}

MapAcceptance accept_curving_map(const std::uint8_t* bytes, std::size_t size, const model::VehicleParams& vehicle,
                                 double transition_m, CurvingMap& map, const model::ContactGeometry* contact_table) {
  MapAcceptance a;
  MapHeader header;
  a.status = parse_curving_map(bytes, size, map, header);
  a.content_hash = header.content_hash;
  a.payload_hash = header.payload_hash;
  if (a.status != FormatStatus::ok) return a;
  a.map_inputs_hash = header.inputs_hash;
  a.map_transition_m = map.grid().transition_m;
  a.expected_inputs_hash = curving_map_inputs_hash(vehicle, map, contact_table);
  if (a.expected_inputs_hash != a.map_inputs_hash) {
    a.status = FormatStatus::inputs_mismatch;
  } else if (map.grid().transition_m != transition_m) {
    a.status = FormatStatus::transition_mismatch;
  }
  if (a.status != FormatStatus::ok) map.clear();
  return a;
}

}  // namespace derail::monitor
