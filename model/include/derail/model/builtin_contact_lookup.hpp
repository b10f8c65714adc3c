#pragma once
// Which built-in contact geometry (constant data) a parameter set names: by its table hash, or by
// its profiles, track and wheel. A table loaded from a file is the host's (vehicle_data): it hands
// the geometry to whoever builds a vehicle (Vehicle's constructor); the model keeps no list of them.
#include <cstdint>

#include "derail/model/contact_geometry.hpp"

namespace derail::model {

// The built-in geometry whose table has this hash, or nullptr.
const ContactGeometry* find_builtin_contact_geometry(std::uint64_t table_hash);

// The built-in geometry of these profiles and this track and wheel, or nullptr.
const ContactGeometry* find_builtin_contact_geometry(const char* wheel_profile, const char* rail_profile,
                                                     double rail_inclination, double gauge_m, double gauge_depth_m,
                                                     double flange_back_spacing_m, double nominal_radius_m);

}  // namespace derail::model
