#include "derail/model/builtin_contact_lookup.hpp"

#include <array>

#include "derail/model/builtin_contact_geometries.hpp"

namespace derail::model {
namespace {

bool same_name(const std::array<char, kContactTableNameBytes>& stored, const char* name) {
  std::size_t i = 0;
  for (; i < stored.size() && name[i] != '\0'; ++i)
    if (stored[i] != name[i]) return false;
  return i < stored.size() && stored[i] == '\0';
}

}  // namespace

const ContactGeometry* find_builtin_contact_geometry(std::uint64_t table_hash) {
  for (const ContactGeometry& g : builtin_contact_geometries())
    if (g.table_hash == table_hash) return &g;
  return nullptr;
}

const ContactGeometry* find_builtin_contact_geometry(const char* wheel_profile, const char* rail_profile,
                                                     double rail_inclination, double gauge_m, double gauge_depth_m,
                                                     double flange_back_spacing_m, double nominal_radius_m) {
  for (const ContactGeometry& g : builtin_contact_geometries()) {
    const ContactTableParams& p = g.params;
    if (same_name(g.wheel_profile, wheel_profile) && same_name(g.rail_profile, rail_profile) &&
        p.rail_inclination == rail_inclination && p.gauge_m == gauge_m && p.gauge_depth_m == gauge_depth_m &&
        p.flange_back_spacing_m == flange_back_spacing_m && p.nominal_radius_m == nominal_radius_m)
      return &g;
  }
  return nullptr;
}

}  // namespace derail::model
