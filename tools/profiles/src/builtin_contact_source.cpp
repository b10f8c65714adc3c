#include "derail/profiles/builtin_contact_source.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "derail/model/builtin_contact_geometries.hpp"
#include "derail/model/contact_geometry.hpp"
#include "derail/model/contact_table.hpp"
#include "derail/model/fnv1a.hpp"
#include "derail/profiles/contact_table_builder.hpp"
#include "derail/profiles/profile_choice.hpp"
#include "derail/profiles/track_placement.hpp"

namespace derail::profiles {
namespace {

// Exact: a hexadecimal floating literal is the double's bits.
std::string hex(double v) { return fmt::format("{:a}", v); }

std::string chars(const std::array<char, model::kContactTableNameBytes>& name) {
  std::string s = "{";
  for (std::size_t i = 0; i < name.size() && name[i] != '\0'; ++i)
    s += fmt::format("{}'{}'", i == 0 ? "" : ", ", name[i]);
  return s + "}";
}

std::string patch_source(const model::ContactPatch& p) {
  return fmt::format("{{{}, {}, {}, {}, {}, {}, {}}}", hex(p.lateral_m), hex(p.rolling_radius_m), hex(p.sin_angle),
                     hex(p.cos_angle), hex(p.rigid_height_m), hex(p.hertz_scale), hex(p.kalker_row));
}

std::string row_source(const model::ContactGeometryRow& r) {
  std::string s = fmt::format("    {{{}, {{{}u, {}u}}, {{{{", hex(r.lateral_position_m), r.present[0], r.present[1]);
  for (std::size_t side = 0; side < 2; ++side) {
    s += side == 0 ? "{{" : ", {{";
    s += patch_source(r.patch[side][0]) + ", " + patch_source(r.patch[side][1]);
    s += "}}";
  }
  return s + "}}},\n";
}

struct Built {
  std::unique_ptr<model::ContactTable> table;
  std::uint64_t hash = 0;
  std::vector<model::ContactGeometryRow> rows;
  model::ContactGeometry geometry;
};

std::string build(const model::BuiltinContactSpec& spec, Built& out) {
  const ProfileChoice wheel = choose_wheel_profile(spec.wheel_profile);
  if (!wheel.ok()) return wheel.error;
  const ProfileChoice rail = choose_rail_profile(spec.rail_profile);
  if (!rail.ok()) return rail.error;
  TrackParams p;
  p.rail_inclination = spec.rail_inclination;
  p.gauge_m = spec.gauge_m;
  p.gauge_depth_m = spec.gauge_depth_m;
  p.flange_back_spacing_m = spec.flange_back_spacing_m;
  p.nominal_radius_m = spec.nominal_radius_m;
  const WheelsetTrackResult placed = place_wheelset(wheel.curve, rail.curve, p);
  if (!placed.ok) return placed.error;
  ContactTableOptions o;
  o.y_max_m = spec.y_max_m;
  o.y_step_m = spec.y_step_m;
  o.search.two_point_gap_m = spec.two_point_gap_m;
  ContactTableBuild b = build_contact_table(placed.track, o);
  if (!b.ok) return b.error;
  std::vector<std::uint8_t> bytes(model::contact_table_bytes(b.table->row_count));
  if (const model::ContactTableStatus s = model::serialize_contact_table(*b.table, bytes);
      s != model::ContactTableStatus::ok)
    return model::contact_table_status_name(s);
  out.hash = model::fnv1a64(std::span(bytes).first(bytes.size() - model::kContactTableTrailerBytes));
  out.rows.resize(static_cast<std::size_t>(b.table->row_count));
  out.geometry = model::derive_contact_geometry(*b.table, out.hash, out.rows);
  if (out.geometry.row_count == 0) return "the table has no centred row";
  out.table = std::move(b.table);
  return "";
}

}  // namespace

BuiltinContactSource builtin_contact_source() {
  BuiltinContactSource r;
  std::vector<Built> built(model::kBuiltinContactSpecs.size());
  for (std::size_t i = 0; i < built.size(); ++i) {
    const model::BuiltinContactSpec& spec = model::kBuiltinContactSpecs[i];
    if (const std::string e = build(spec, built[i]); !e.empty()) {
      r.error = fmt::format("{} on {}, r0 {:g} mm: {}", spec.wheel_profile, spec.rail_profile,
                            spec.nominal_radius_m * 1e3, e);
      return r;
    }
  }
  std::string& s = r.source;
  s += "// Generated at build time by derail-builtin-contact (tools/profiles) from\n"
       "// model/include/derail/model/builtin_contact_geometries.hpp: do not edit.\n"
       "#include \"derail/model/builtin_contact_geometries.hpp\"\n\n"
       "namespace derail::model {\nnamespace {\n\n";
  for (std::size_t i = 0; i < built.size(); ++i) {
    const Built& b = built[i];
    const std::size_t bytes = b.rows.size() * sizeof(model::ContactGeometryRow);
    const model::BuiltinContactSpec& spec = model::kBuiltinContactSpecs[i];
    const std::string line = fmt::format(
        "{} on {} 1:{:g}, gauge {:g} mm, flange back {:g} mm, r0 {:g} mm: {} rows, {} bytes, table {:016x}\n",
        spec.wheel_profile, spec.rail_profile, 1.0 / spec.rail_inclination, spec.gauge_m * 1e3,
        spec.flange_back_spacing_m * 1e3, spec.nominal_radius_m * 1e3, b.rows.size(), bytes, b.hash);
    r.summary += line;
    s += "// " + line;
    s += fmt::format("constexpr ContactGeometryRow kRows{}[{}] = {{\n", i, b.rows.size());
    for (const model::ContactGeometryRow& row : b.rows) s += row_source(row);
    s += "};\n\n";
  }
  s += fmt::format("constexpr std::array<ContactGeometry, {}> kGeometries{{{{\n", built.size());
  for (std::size_t i = 0; i < built.size(); ++i) {
    const model::ContactGeometry& g = built[i].geometry;
    const model::ContactTableParams& p = g.params;
    s += fmt::format(
        "    {{kRows{}, {}, {}, {},\n     {{{}, {}, {}, {}, {}, {}, {}, {}}},\n     {}, {}, 0x{:016x}u, {}, {}}},\n", i,
        g.row_count, g.first_index, hex(g.y_step_m), hex(p.nominal_radius_m), hex(p.gauge_m), hex(p.gauge_depth_m),
        hex(p.flange_back_spacing_m), hex(p.rail_inclination), hex(p.two_point_gap_m), hex(p.contact_half_spacing_m),
        hex(p.taping_half_spacing_m), chars(g.wheel_profile), chars(g.rail_profile), g.table_hash,
        hex(g.centre_approach_scale), g.mirrored);
  }
  s += "}};\n\n}  // namespace\n\nstd::span<const ContactGeometry> builtin_contact_geometries() { return kGeometries; "
       "}\n\n"
       "}  // namespace derail::model\n";
  r.ok = true;
  return r;
}

}  // namespace derail::profiles
