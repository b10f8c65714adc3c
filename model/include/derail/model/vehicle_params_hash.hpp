#pragma once
// The canonical hash of a parameter set: every field of VehicleParams by its IEEE 754 bits, in the
// order of kParamFields, then the bump-stop table, the creep law, the contact model, the profile
// names and the contact table's hash (so a map built with another table is another map's). Equal parameter sets give
// equal hashes on every target; any change of any value changes it.
#include <cstdint>

#include "derail/model/fnv1a.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/model/vehicle_params_fields.hpp"

namespace derail::model {

inline void hash_vehicle_params(Fnv1a& h, const VehicleParams& p) {
  for (const ParamField& f : kParamFields) h.add(p.*f.member);
  const BumpStop& b = p.lateral_bump_stop;
  h.add(b.free_gap_m);
  h.add_u64(static_cast<std::uint64_t>(b.points));
  for (int i = 0; i < BumpStop::kMaxPoints; ++i) {
    h.add(b.deflection_m[static_cast<unsigned>(i)]);
    h.add(b.force_N[static_cast<unsigned>(i)]);
  }
  h.add_u64(static_cast<std::uint64_t>(p.creep_law));
  h.add_u64(static_cast<std::uint64_t>(p.contact_model));
  h.add(p.wheel_profile.data(), p.wheel_profile.size());
  h.add(p.rail_profile.data(), p.rail_profile.size());
  h.add_u64(p.contact_table_hash);
}

}  // namespace derail::model
