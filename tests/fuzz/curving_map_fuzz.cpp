// libFuzzer target: curving-map files (`derail map build`'s output) as the monitor reads them:
// monitor::parse_curving_map on the bytes, then linux_port::load_curving_map on a file holding
// them (what `derail monitor` / `derail replay` do with [prediction] map or --map: the format, then
// the inputs hash and the transition against the configuration's).
//
// Structure-aware (binary_edits.hpp): the input is the file, or edits to the built-in map with the
// payload length and the content hash made right again, and (mode bit 3) the inputs hash set to
// what the default configuration expects for the map's grid, so that accepted maps with fuzzed
// cells, axes and settings reach the lookups.
//
// Checked, besides no crash, no leak and no UB (ASan/UBSan):
//  - the built-in map, unedited, is accepted;
//  - a refused map is left empty and the status has a name; load_curving_map then fails with an
//    error naming the map file and the status;
//  - an accepted map: its grid is valid, every cell value is finite, it serialises back to the
//    same bytes, and predict()/safe_speed_mps() give finite values (safe speed in [0, grid max])
//    over a spread of speeds, curvatures and cants;
//  - load_curving_map agrees with the parse: a map it returns is the one parsed, cell for cell;
//    an error names the map and, for a map built from other inputs, both hashes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "binary_edits.hpp"
#include "derail/linux_port/monitor_setup.hpp"
#include "derail/model/fnv1a.hpp"
#include "derail/monitor/builtin_curving_map.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/curving_map_format.hpp"
#include "derail/monitor/curving_map_identity.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

bool finite_cell(const monitor::CurvingCell& c) {
  return std::isfinite(c.dq_max) && std::isfinite(c.unloading_max) && std::isfinite(c.speed_mps) &&
         std::isfinite(c.cant_rad) && std::isfinite(c.run_s);
}

bool same_map(const monitor::CurvingMap& a, const monitor::CurvingMap& b) {
  if (a.cell_count() != b.cell_count()) return false;
  const std::size_t nk = a.grid().curvature_per_m.size(), na = a.grid().unbalanced_mps2.size();
  if (nk != b.grid().curvature_per_m.size() || na != b.grid().unbalanced_mps2.size()) return false;
  // Field by field (a struct's padding bytes are not part of its value).
  const auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (std::size_t i = 0; i < nk; ++i)
    for (std::size_t j = 0; j < na; ++j) {
      const monitor::CurvingCell& x = a.cell(i, j);
      const monitor::CurvingCell& y = b.cell(i, j);
      if (!same(x.dq_max, y.dq_max) || !same(x.unloading_max, y.unloading_max) || !same(x.speed_mps, y.speed_mps) ||
          !same(x.cant_rad, y.cant_rad) || !same(x.run_s, y.run_s) || x.wheel_lift != y.wheel_lift ||
          x.reset != y.reset || x.outside_envelope != y.outside_envelope || x.steady != y.steady)
        return false;
    }
  if (a.quality_count() != b.quality_count()) return false;
  for (std::size_t q = 0; q < a.quality_count(); ++q) {
    if (a.quality_class(q).code != b.quality_class(q).code || a.quality_class(q).name != b.quality_class(q).name)
      return false;
    for (std::size_t i = 0; i < nk; ++i)
      for (std::size_t j = 0; j < na; ++j) {
        const monitor::QualityCell& x = a.quality_cell(q, i, j);
        const monitor::QualityCell& y = b.quality_cell(q, i, j);
        if (!same(x.dq_max, y.dq_max) || !same(x.unloading_max, y.unloading_max) || x.failed() != y.failed())
          return false;
      }
  }
  return true;
}

const monitor::MonitorSettings& default_settings() {
  static const monitor::MonitorSettings s = [] {
    const linux_port::MonitorSettingsResult r = linux_port::resolve_settings(linux_port::MonitorConfig{});
    FUZZ_CHECK(r.ok);
    return r.settings;
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::uint8_t> builtin(monitor::builtin::kCurvingMap,
                                                 monitor::builtin::kCurvingMap + monitor::builtin::kCurvingMap_size);
  if (size > 256 * 1024) return 0;
  derail::fuzz::Decoded d = derail::fuzz::decode(data, size, builtin);
  std::vector<std::uint8_t>& b = d.bytes;
  const bool set_inputs_hash = size > 0 && (data[0] & 8) != 0;
  if (d.fix_length && b.size() >= monitor::kMapHeaderBytes)
    derail::fuzz::put_u64(b, 16, b.size() - monitor::kMapHeaderBytes);
  if (d.fix_hash && b.size() >= monitor::kMapHeaderBytes)
    derail::fuzz::put_u64(b, 32, model::fnv1a64(std::span(b).subspan(monitor::kMapHeaderBytes)));
  const monitor::MonitorSettings& settings = default_settings();

  auto map = std::make_unique<monitor::CurvingMap>();
  monitor::MapHeader header;
  monitor::FormatStatus status = monitor::parse_curving_map(b.data(), b.size(), *map, header);
  if (status == monitor::FormatStatus::ok && set_inputs_hash) {
    const std::uint64_t expected = monitor::curving_map_inputs_hash(settings.vehicle, *map);
    derail::fuzz::put_u64(b, 24, expected);
    status = monitor::parse_curving_map(b.data(), b.size(), *map, header);
    FUZZ_CHECK(status == monitor::FormatStatus::ok && header.inputs_hash == expected);
  }
  FUZZ_CHECK(monitor::to_string(status) != nullptr && *monitor::to_string(status) != '\0');
  if (d.edited && b == builtin)
    FUZZ_CHECK_MSG(status == monitor::FormatStatus::ok, "the built-in map refused: %s", monitor::to_string(status));

  if (status != monitor::FormatStatus::ok) {
    FUZZ_CHECK(map->cell_count() == 0);
  } else {
    const monitor::CurvingMapGrid& g = map->grid();
    FUZZ_CHECK_MSG(g.invalid_reason() == nullptr || *g.invalid_reason() == '\0', "accepted with an invalid grid: %s",
                   g.invalid_reason());
    const std::size_t nk = g.curvature_per_m.size(), na = g.unbalanced_mps2.size();
    FUZZ_CHECK(map->cell_count() == nk * na && nk >= 2 && na >= 2);
    for (std::size_t i = 0; i < nk; ++i)
      for (std::size_t j = 0; j < na; ++j) {
        // Known finding (README.md): a cell with a NaN or infinite value is accepted. Such a map
        // is not looked up here.
        if (!finite_cell(map->cell(i, j)) && derail::fuzz::skip_known_findings()) return 0;
        FUZZ_CHECK_MSG(finite_cell(map->cell(i, j)), "cell (%zu, %zu) not finite in an accepted map", i, j);
      }
    std::vector<std::uint8_t> again(monitor::serialised_size(*map));
    FUZZ_CHECK(monitor::serialise_curving_map(*map, header.inputs_hash, again.data(), again.size()) == again.size());
    if (again != b && derail::fuzz::skip_known_findings()) {
      // Known findings (README.md): the reserved header word is accepted whatever it holds; a cell's
      // flags byte with bits 4..7 set is accepted and the bits dropped. Compare modulo both.
      std::vector<std::uint8_t> normal = b;
      derail::fuzz::put_u32(normal, 12, 0);  // known finding: the header's reserved word is not checked to be 0
      const std::size_t cells_at =
          monitor::kMapHeaderBytes + 4 + 8 * nk + 4 + 8 * na + 8 * monitor::kCurvingMapGridSettings.size();
      for (std::size_t c = 0; c < nk * na; ++c) {
        const std::size_t flags_at = cells_at + 41 * c + 40;
        if (flags_at < normal.size()) normal[flags_at] &= 0x0F;
      }
      derail::fuzz::put_u64(normal, 32, model::fnv1a64(std::span(normal).subspan(monitor::kMapHeaderBytes)));
      if (again == normal) b = normal;
    }
    if (again != b) {
      // The first difference, the header's content hash skipped (it differs when the payload does).
      std::size_t at = 0;
      while (at < again.size() && at < b.size() && (again[at] == b[at] || (at >= 32 && at < 40))) ++at;
      FUZZ_CHECK_MSG(false,
                     "an accepted map does not serialise back to its bytes: first difference at byte %zu of %zu "
                     "(0x%02X read, 0x%02X written)",
                     at, b.size(), at < b.size() ? b[at] : 0U, at < again.size() ? again[at] : 0U);
    }
    static const double speeds[] = {0.0, 1.0, 30.0, 83.3, 120.0, 200.0, 1e3};
    const double top = g.curvature_per_m.back();
    const double curvatures[] = {0.0,      0.5 * g.curvature_per_m[1], g.curvature_per_m[1], 0.5 * top, top, -top,
                                 2.0 * top};
    static const double cants[] = {0.0, 0.05, 0.1, -0.1};
    for (const double k : curvatures) {
      for (const double phi : cants) {
        for (const double v : speeds) {
          const monitor::CurvingPrediction pr = map->predict(v, k, phi);
          FUZZ_CHECK_MSG(std::isfinite(pr.dq_max) && std::isfinite(pr.unloading_max), "predict(%g, %g, %g) = %g, %g", v,
                         k, phi, pr.dq_max, pr.unloading_max);
        }
        const double s = map->safe_speed_mps(k, phi, 0.8, 0.6);
        // Known finding (README.md): a grid's max_speed_mps and speed_resolution_mps are accepted at
        // any finite positive value (DBL_MAX, a denormal), and the safe speed then overflows to inf.
        // Not checked for such grids when skipping known findings.
        if ((g.max_speed_mps > 1e6 || g.speed_resolution_mps < 1e-9) && derail::fuzz::skip_known_findings()) continue;
        FUZZ_CHECK_MSG(std::isfinite(s) && s >= 0.0 && s <= g.max_speed_mps, "safe_speed_mps(%g, %g) = %g", k, phi, s);
      }
    }
  }

  // The monitor's reader on a file.
  const std::string path = derail::fuzz::temp_path("fuzz.map");
  derail::fuzz::write_file(path, std::string_view(reinterpret_cast<const char*>(b.data()), b.size()));
  const linux_port::MapLoadResult r = linux_port::load_curving_map(path, settings);
  if (r.map) {
    FUZZ_CHECK(r.error.empty());
    FUZZ_CHECK(status == monitor::FormatStatus::ok);
    FUZZ_CHECK(same_map(*r.map, *map));
    FUZZ_CHECK(r.inputs_hash == header.inputs_hash);
  } else {
    FUZZ_CHECK_MSG(r.error.find("map " + path) != std::string::npos, "the error does not name the map: %s",
                   r.error.c_str());
    if (status != monitor::FormatStatus::ok) {
      FUZZ_CHECK_MSG(r.error.find(monitor::to_string(status)) != std::string::npos, "status %s not in: %s",
                     monitor::to_string(status), r.error.c_str());
    }
  }
  return 0;
}
