#include "derail/model/contact_geometry_registry.hpp"

#include <array>

#include "derail/model/builtin_contact_geometries.hpp"

namespace derail::model {
namespace {

std::array<const ContactGeometry*, kMaxRegisteredContactGeometries> g_registered{};
int g_registered_count = 0;

bool same_name(const std::array<char, kContactTableNameBytes>& stored, const char* name) {
  std::size_t i = 0;
  for (; i < stored.size() && name[i] != '\0'; ++i)
    if (stored[i] != name[i]) return false;
  return i < stored.size() && stored[i] == '\0';
}

}  // namespace

const ContactGeometry* find_contact_geometry(std::uint64_t table_hash) {
  for (const ContactGeometry& g : builtin_contact_geometries())
    if (g.table_hash == table_hash) return &g;
  for (int i = 0; i < g_registered_count; ++i)
    if (g_registered[static_cast<std::size_t>(i)]->table_hash == table_hash) return g_registered[static_cast<std::size_t>(i)];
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

bool register_contact_geometry(const ContactGeometry* geometry) {
  if (geometry == nullptr) return false;
  if (find_contact_geometry(geometry->table_hash) != nullptr) return true;
  if (g_registered_count >= kMaxRegisteredContactGeometries) return false;
  g_registered[static_cast<std::size_t>(g_registered_count++)] = geometry;
  return true;
}

}  // namespace derail::model
