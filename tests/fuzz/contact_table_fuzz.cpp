// libFuzzer target: contact-table files (`derail profile table --out FILE.table`, named by a
// vehicle's contact_table key): model::parse_contact_table on the bytes, the model's view derived
// from an accepted table (derive_contact_geometry) and looked up, and
// vehicle_data::resolve_contact_table on a file holding them (the file checks, the read, the parse
// and the hash check of vehicle_data's reader).
//
// Structure-aware (binary_edits.hpp): the input is the file, or edits to a small synthesised valid
// table (5 rows around y = 0, the default vehicle's track) with the row count (mode bit 1) and the
// FNV-1a trailer (mode bit 2) made right again, so that the value checks are reached.
//
// Checked, besides no crash, no leak and no UB (ASan/UBSan):
//  - the synthesised table, unedited, is accepted;
//  - a refused table is left empty; resolve_contact_table then fails naming the file and the
//    status (key contact_table);
//  - an accepted table serialises back to the same bytes; lookups at, between and beyond its rows
//    (and at NaN) give rows with the documented flags; the derived geometry has as many rows or
//    none; resolve_contact_table with another hash fails on key contact_table_hash naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "binary_edits.hpp"
#include "derail/model/contact_geometry.hpp"
#include "derail/model/contact_table.hpp"
#include "derail/model/fnv1a.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/vehicle_data/contact_table_file.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

std::vector<std::uint8_t> synthesised_table() {
  const model::VehicleParams v = model::default_high_speed_vehicle();
  auto t = std::make_unique<model::ContactTable>();
  t->first_index = -2;
  t->y_step_m = 0.0005;
  t->params.nominal_radius_m = v.wheel_radius_m;
  t->params.gauge_m = v.track_gauge_m;
  t->params.gauge_depth_m = v.gauge_depth_m;
  t->params.flange_back_spacing_m = v.flange_back_spacing_m;
  t->params.rail_inclination = v.rail_inclination;
  t->params.two_point_gap_m = 1e-5;
  t->params.contact_half_spacing_m = 0.75;
  t->params.taping_half_spacing_m = 0.75;
  std::memcpy(t->wheel_profile.data(), "S1002", 5);
  std::memcpy(t->rail_profile.data(), "60E1", 4);
  t->wheel_fingerprint = 1;
  t->rail_fingerprint = 2;
  t->row_count = 5;
  for (int i = 0; i < t->row_count; ++i) {
    const double y = t->y_at(i);
    model::ContactTableRow& r = t->rows[static_cast<std::size_t>(i)];
    r.roll_rad = -0.05 * y;
    r.vertical_m = 0.02 * y * y;
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? y : -y;
      model::WheelContact& w = r.wheel[static_cast<std::size_t>(side)];
      w.present = i == 4 ? 3U : 1U;
      for (int k = 0; k < 2; ++k) {
        model::ContactPoint& p = w.point[static_cast<std::size_t>(k)];
        p.wheel_lateral_m = -s + 0.01 * k;
        p.rail_lateral_m = 0.001 * k;
        p.track_lateral_m = 0.75 + s;
        p.rolling_radius_m = v.wheel_radius_m + 0.025 * s + 0.01 * k;
        p.contact_angle_rad = 0.025 + 0.5 * s + 0.9 * k;
        p.wheel_longitudinal_curvature_1pm = 1.0 / p.rolling_radius_m;
        p.wheel_transverse_curvature_1pm = 1.0 / 0.3;
        p.rail_transverse_curvature_1pm = 1.0 / 0.3;
        p.gap_m = 1e-6 * k;
      }
    }
  }
  std::vector<std::uint8_t> out(model::contact_table_bytes(t->row_count));
  FUZZ_CHECK(model::serialize_contact_table(*t, out) == model::ContactTableStatus::ok);
  return out;
}

bool finite_row(const model::ContactTableRow& r) {
  if (!std::isfinite(r.roll_rad) || !std::isfinite(r.vertical_m)) return false;
  for (const auto& w : r.wheel)
    for (int k = 0; k < 2; ++k) {
      if (!w.has(k)) continue;
      const auto& p = w.point[static_cast<std::size_t>(k)];
      for (const double v : {p.wheel_lateral_m, p.rail_lateral_m, p.track_lateral_m, p.rolling_radius_m,
                             p.contact_angle_rad, p.wheel_longitudinal_curvature_1pm, p.wheel_transverse_curvature_1pm,
                             p.rail_transverse_curvature_1pm, p.gap_m})
        if (!std::isfinite(v)) return false;
    }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::uint8_t> base = synthesised_table();
  if (size > 512 * 1024) return 0;
  derail::fuzz::Decoded d = derail::fuzz::decode(data, size, base);
  std::vector<std::uint8_t>& b = d.bytes;
  constexpr std::size_t kFixed = model::kContactTableHeaderBytes + model::kContactTableTrailerBytes;
  if (d.fix_length && b.size() >= kFixed && (b.size() - kFixed) % model::kContactTableRowBytes == 0)
    derail::fuzz::put_u32(b, 16, static_cast<std::uint32_t>((b.size() - kFixed) / model::kContactTableRowBytes));
  if (d.fix_hash && b.size() >= kFixed)
    derail::fuzz::put_u64(b, b.size() - 8, model::fnv1a64(std::span(b).first(b.size() - 8)));

  auto table = std::make_unique<model::ContactTable>();
  const model::ContactTableStatus s = model::parse_contact_table(b, *table);
  FUZZ_CHECK(model::contact_table_status_name(s) != nullptr && *model::contact_table_status_name(s) != '\0');
  if (b == base)
    FUZZ_CHECK_MSG(s == model::ContactTableStatus::ok, "the synthesised table refused: %s",
                   model::contact_table_status_name(s));

  const std::string path = derail::fuzz::temp_path("fuzz.table");
  derail::fuzz::write_file(path, std::string_view(reinterpret_cast<const char*>(b.data()), b.size()));
  model::VehicleParams params = model::default_high_speed_vehicle();

  if (s != model::ContactTableStatus::ok) {
    FUZZ_CHECK(table->row_count == 0);
    const vehicle_data::ContactTableResolve r = vehicle_data::resolve_contact_table(path, "", params);
    FUZZ_CHECK(!r.ok);
    FUZZ_CHECK_MSG(r.error.find(path) != std::string::npos, "the error does not name the file: %s", r.error.c_str());
    FUZZ_CHECK_MSG(r.error.find(model::contact_table_status_name(s)) != std::string::npos, "status %s not in: %s",
                   model::contact_table_status_name(s), r.error.c_str());
    FUZZ_CHECK(std::string(r.key) == "contact_table");
    return 0;
  }

  const int n = table->row_count;
  FUZZ_CHECK(n >= 1 && n <= model::kContactTableMaxRows);
  std::vector<std::uint8_t> again(model::contact_table_bytes(n));
  FUZZ_CHECK(model::serialize_contact_table(*table, again) == model::ContactTableStatus::ok);
  FUZZ_CHECK_MSG(again == b, "an accepted table does not serialise back to its bytes");
  for (int i = 0; i < n; ++i) FUZZ_CHECK(finite_row(table->rows[static_cast<std::size_t>(i)]));

  // The model's view of it.
  const std::uint64_t hash = model::fnv1a64(std::span(b).first(b.size() - model::kContactTableTrailerBytes));
  std::vector<model::ContactGeometryRow> rows(static_cast<std::size_t>(n));
  // Known finding (README.md): derive_contact_geometry negates first_index, which overflows at
  // INT32_MIN (the parser accepts it). Not derived when skipping known findings.
  if (table->first_index == std::numeric_limits<std::int32_t>::min() && derail::fuzz::skip_known_findings()) return 0;
  const model::ContactGeometry g = model::derive_contact_geometry(*table, hash, rows);
  FUZZ_CHECK(g.row_count == 0 || g.row_count == n);

  // Lookups: at each end, between rows, beyond, NaN.
  const double lo = table->y_min_m(), hi = table->y_max_m();
  if (std::isfinite(lo) && std::isfinite(hi)) {
    // Known finding (README.md): with a grid away from y = 0 (first index -8194: y = -4.1 m) a first or last
    // row's own y rounds to outside the range. The row returned must be that row either way.
    const bool far_grid = std::abs(static_cast<long long>(table->first_index)) + n > 64;
    const model::ContactLookup at_lo = model::lookup_contact(*table, lo);
    if (at_lo.flags == model::kContactLookupBelowRange && far_grid && derail::fuzz::skip_known_findings()) {
      FUZZ_CHECK(at_lo.row.roll_rad == table->rows[0].roll_rad && at_lo.row.vertical_m == table->rows[0].vertical_m);
    } else
      FUZZ_CHECK_MSG(at_lo.flags == model::kContactLookupInRange,
                     "lookup at the first row's y %.17g (first index %d, "
                     "step %.17g, %d rows): flags %u",
                     lo, table->first_index, table->y_step_m, n, static_cast<unsigned>(at_lo.flags));
    const model::ContactLookup at_hi = model::lookup_contact(*table, hi);
    if (at_hi.flags == model::kContactLookupAboveRange && far_grid && derail::fuzz::skip_known_findings()) {
      const model::ContactTableRow& last = table->rows[static_cast<std::size_t>(n - 1)];
      FUZZ_CHECK(at_hi.row.roll_rad == last.roll_rad && at_hi.row.vertical_m == last.vertical_m &&
                 at_hi.row.wheel[0].present == last.wheel[0].present &&
                 at_hi.row.wheel[1].present == last.wheel[1].present);
    } else
      FUZZ_CHECK_MSG(at_hi.flags == model::kContactLookupInRange,
                     "lookup at the last row's y %.17g (first index %d, "
                     "step %.17g, %d rows): flags %u",
                     hi, table->first_index, table->y_step_m, n, static_cast<unsigned>(at_hi.flags));
    const model::ContactLookup mid = model::lookup_contact(*table, lo + 0.37 * (hi - lo));
    FUZZ_CHECK(mid.flags == model::kContactLookupInRange);
    const double below = lo - std::fabs(table->y_step_m);
    if (below < lo) FUZZ_CHECK(model::lookup_contact(*table, below).flags == model::kContactLookupBelowRange);
  }
  FUZZ_CHECK(model::lookup_contact(*table, std::numeric_limits<double>::quiet_NaN()).flags ==
             model::kContactLookupNotFinite);

  // vehicle_data's reader on the file: with another hash it must refuse on that key, naming the file.
  params.contact_table_hash = hash ^ 1U;
  const vehicle_data::ContactTableResolve r = vehicle_data::resolve_contact_table(path, "", params);
  FUZZ_CHECK(!r.ok);
  FUZZ_CHECK_MSG(std::string(r.key) == "contact_table_hash" && r.error.find(path) != std::string::npos, "key %s: %s",
                 r.key, r.error.c_str());
  return 0;
}
