#include "derail/vehicle_data/contact_table_file.hpp"

#include <fmt/format.h>

#include <deque>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <vector>

#include "derail/files/file_checks.hpp"
#include "derail/model/builtin_contact_lookup.hpp"
#include "derail/model/contact_table.hpp"
#include "derail/model/fnv1a.hpp"

namespace derail::vehicle_data {
namespace {

std::string name_of(const std::array<char, model::kContactTableNameBytes>& n) { return std::string(n.data()); }

// Loaded tables live as long as the process: vehicles refer to their rows. The host's store, not
// the model's: the geometry reaches a vehicle through its constructor.
struct Loaded {
  std::vector<model::ContactGeometryRow> rows;
  model::ContactGeometry geometry;
};
std::mutex g_mutex;
std::deque<Loaded> g_loaded;  // a deque: growing it leaves the geometries handed out where they are

// The built-in table of this hash, or one this process loaded before (g_mutex held).
const model::ContactGeometry* find_known(std::uint64_t hash) {
  if (const model::ContactGeometry* g = model::find_builtin_contact_geometry(hash)) return g;
  for (const Loaded& l : g_loaded)
    if (l.geometry.table_hash == hash) return &l.geometry;
  return nullptr;
}

std::string read_whole(const std::string& path, std::vector<std::uint8_t>& out) {
  if (const files::FileCheck c = files::check_file(path, files::FileKind::map); !c.ok) return c.error;
  std::ifstream f(path, std::ios::binary);
  if (!f) return path + ": cannot open file";
  out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  if (f.bad()) return path + ": read error";
  return "";
}

}  // namespace

std::string contact_table_mismatch(const model::ContactGeometry& t, const model::VehicleParams& p) {
  const model::ContactTableParams& q = t.params;
  if (name_of(t.wheel_profile) != name_of(p.wheel_profile))
    return fmt::format("wheel profile {}, the vehicle's {}", name_of(t.wheel_profile), name_of(p.wheel_profile));
  if (name_of(t.rail_profile) != name_of(p.rail_profile))
    return fmt::format("rail profile {}, the vehicle's {}", name_of(t.rail_profile), name_of(p.rail_profile));
  if (q.rail_inclination != p.rail_inclination)
    return fmt::format("rail inclination {:g}, the vehicle's {:g}", q.rail_inclination, p.rail_inclination);
  if (q.gauge_m != p.track_gauge_m)
    return fmt::format("gauge {:g} mm, the vehicle's {:g} mm", q.gauge_m * 1e3, p.track_gauge_m * 1e3);
  if (q.gauge_depth_m != p.gauge_depth_m)
    return fmt::format("gauge depth {:g} mm, the vehicle's {:g} mm", q.gauge_depth_m * 1e3, p.gauge_depth_m * 1e3);
  if (q.flange_back_spacing_m != p.flange_back_spacing_m)
    return fmt::format("flange-back spacing {:g} mm, the vehicle's {:g} mm", q.flange_back_spacing_m * 1e3,
                       p.flange_back_spacing_m * 1e3);
  if (q.nominal_radius_m != p.wheel_radius_m)
    return fmt::format("nominal rolling radius {:g} mm, the vehicle's wheel_radius_m {:g} mm", q.nominal_radius_m * 1e3,
                       p.wheel_radius_m * 1e3);
  return "";
}

ContactTableResolve resolve_contact_table(const std::string& table, const std::string& dir,
                                          const model::VehicleParams& p) {
  ContactTableResolve r;
  if (table == kBuiltinContactTable) {
    const model::ContactGeometry* g = model::find_builtin_contact_geometry(
        p.wheel_profile.data(), p.rail_profile.data(), p.rail_inclination, p.track_gauge_m, p.gauge_depth_m,
        p.flange_back_spacing_m, p.wheel_radius_m);
    if (g == nullptr) {
      r.key = "contact_table";
      r.error = fmt::format(
          "no built-in table for {} on {}, 1:{:g}, gauge {:g} mm, flange backs {:g} mm, r0 {:g} mm: "
          "build one (derail profile table --out FILE.table) and name it here",
          name_of(p.wheel_profile), name_of(p.rail_profile), p.rail_inclination > 0.0 ? 1.0 / p.rail_inclination : 0.0,
          p.track_gauge_m * 1e3, p.flange_back_spacing_m * 1e3, p.wheel_radius_m * 1e3);
      return r;
    }
    if (g->table_hash != p.contact_table_hash) {
      r.key = "contact_table_hash";
      r.error = fmt::format("{:016x} is not the built-in table's {:016x} (the file was written by another build)",
                            p.contact_table_hash, g->table_hash);
      return r;
    }
    r.ok = true;
    r.table = g;
    return r;
  }
  const std::string path = !table.empty() && table[0] != '/' && !dir.empty() ? dir + "/" + table : table;
  r.key = "contact_table";
  std::vector<std::uint8_t> bytes;
  if (const std::string e = read_whole(path, bytes); !e.empty()) {
    r.error = e;
    return r;
  }
  auto parsed = std::make_unique<model::ContactTable>();  // ~330 kB: never on the stack
  if (const model::ContactTableStatus s = model::parse_contact_table(bytes, *parsed);
      s != model::ContactTableStatus::ok) {
    r.error = fmt::format("{}: {}", path, model::contact_table_status_name(s));
    return r;
  }
  const std::uint64_t hash = model::fnv1a64(std::span(bytes).first(bytes.size() - model::kContactTableTrailerBytes));
  if (hash != p.contact_table_hash) {
    r.key = "contact_table_hash";
    r.error = fmt::format("{:016x} is not the hash of {} ({:016x})", p.contact_table_hash, path, hash);
    return r;
  }
  const std::lock_guard lock(g_mutex);
  if (const model::ContactGeometry* known = find_known(hash)) {
    // The same bytes again (or a built-in table's): still checked against this vehicle.
    if (const std::string m = contact_table_mismatch(*known, p); !m.empty()) {
      r.error = fmt::format("{}: built for {}", path, m);
      return r;
    }
    r.ok = true;
    r.table = known;
    return r;
  }
  Loaded& l = g_loaded.emplace_back();
  l.rows.resize(static_cast<std::size_t>(parsed->row_count));
  l.geometry = model::derive_contact_geometry(*parsed, hash, l.rows);
  if (l.geometry.row_count == 0) {
    g_loaded.pop_back();
    r.error = path + ": the table has no row at y = 0";
    return r;
  }
  if (const std::string m = contact_table_mismatch(l.geometry, p); !m.empty()) {
    g_loaded.pop_back();
    r.error = fmt::format("{}: built for {}", path, m);
    return r;
  }
  r.ok = true;
  r.table = &l.geometry;
  return r;
}

}  // namespace derail::vehicle_data
