#pragma once
// Which contact geometry a parameter set's table hash names: a built-in one (constant data) or one
// a host program registered after loading a table file. Registration is for set-up (before vehicles
// are built on other threads); the model only reads. Fixed capacity, no heap.
#include <cstdint>

#include "derail/model/contact_geometry.hpp"

namespace derail::model {

inline constexpr int kMaxRegisteredContactGeometries = 8;

// The geometry whose table has this hash, or nullptr.
const ContactGeometry* find_contact_geometry(std::uint64_t table_hash);

// The built-in geometry of these profiles and this track and wheel, or nullptr.
const ContactGeometry* find_builtin_contact_geometry(const char* wheel_profile, const char* rail_profile,
                                                     double rail_inclination, double gauge_m, double gauge_depth_m,
                                                     double flange_back_spacing_m, double nominal_radius_m);

// Makes `geometry` (which must outlive every vehicle using it) findable by its hash. True if it is
// now registered (or already was); false when the registry is full.
bool register_contact_geometry(const ContactGeometry* geometry);

}  // namespace derail::model
