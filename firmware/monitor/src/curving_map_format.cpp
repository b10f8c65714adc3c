#include "derail/monitor/curving_map_format.hpp"

#include <cmath>
#include <cstring>

#include "byte_frame.hpp"
#include "le_bytes.hpp"

namespace derail::monitor {
namespace {

constexpr frame::Format kFormat{{'D', 'R', 'L', 'M', 'A', 'P', 0, 0}, kCurvingMapFormatVersion, true};
static_assert(kFormat.header_bytes() == kMapHeaderBytes);
constexpr std::size_t kCellBytes = 5 * 8 + 1;
constexpr std::size_t kQualityCellBytes = 2 * 8 + 1;
constexpr std::size_t kQualityClassBytes =
    1 + kQualityNameBytes + 1 + 8 + 4 + 4 + 8 + 8 * kQualityStatisticsSettings.size();

enum CellFlag : std::uint8_t { kLift = 1, kReset = 2, kOutside = 4, kSteady = 8 };

std::size_t payload_size(const CurvingMapGrid& g, std::size_t classes) {
  const std::size_t nk = g.curvature_per_m.size(), na = g.unbalanced_mps2.size();
  return 4 + 8 * nk + 4 + 8 * na + 8 * kCurvingMapGridSettings.size() + 4 + kQualityClassBytes * classes +
         kCellBytes * nk * na + kQualityCellBytes * nk * na * classes;
}

// A class definition the map can use: a class code, a name of printable characters (NUL-padded),
// a known source, at least one section and finite, positive statistics.
bool usable(const TrackQualityClass& q) {
  if (!valid_quality_code(q.code) || q.code == kQualityIdeal) return false;
  if (q.name[0] == '\0' || q.name[kQualityNameBytes - 1] != '\0') return false;
  bool end = false;
  for (char c : q.name) {
    if (c == '\0')
      end = true;
    else if (end || c <= ' ' || c > '~')
      return false;
  }
  if (q.source != QualitySource::spectrum && q.source != QualitySource::measured) return false;
  if (q.seeds == 0 || q.sections_per_run == 0) return false;
  for (double QualityStatistics::*s : kQualityStatisticsSettings)
    if (!std::isfinite(q.statistics.*s) || q.statistics.*s < 0.0) return false;
  return q.statistics.section_m > 0.0 && q.statistics.percentile > 0.0 && q.statistics.percentile <= 100.0;
}

}  // namespace

std::size_t serialised_size(const CurvingMap& map) {
  return kMapHeaderBytes + payload_size(map.grid(), map.quality_count());
}

std::size_t serialise_curving_map(const CurvingMap& map, std::uint64_t inputs_hash, std::uint8_t* out,
                                  std::size_t capacity) {
  const std::size_t total = serialised_size(map);
  if (capacity < total || map.cell_count() == 0) return 0;
  const CurvingMapGrid& g = map.grid();
  le::Writer w{out + kMapHeaderBytes};
  w.u32(static_cast<std::uint32_t>(g.curvature_per_m.size()));
  for (double k : g.curvature_per_m) w.f64(k);
  w.u32(static_cast<std::uint32_t>(g.unbalanced_mps2.size()));
  for (double a : g.unbalanced_mps2) w.f64(a);
  for (double CurvingMapGrid::*s : kCurvingMapGridSettings) w.f64(g.*s);
  w.u32(static_cast<std::uint32_t>(map.quality_count()));
  for (std::size_t q = 0; q < map.quality_count(); ++q) {
    visit_fields(map.quality_class(q), w);
  }
  for (std::size_t i = 0; i < g.curvature_per_m.size(); ++i) {
    for (std::size_t j = 0; j < g.unbalanced_mps2.size(); ++j) {
      const CurvingCell& c = map.cell(i, j);
      w.f64(c.dq_max);
      w.f64(c.unloading_max);
      w.f64(c.speed_mps);
      w.f64(c.cant_rad);
      w.f64(c.run_s);
      w.u8(static_cast<std::uint8_t>((c.wheel_lift ? kLift : 0) | (c.reset ? kReset : 0) |
                                     (c.outside_envelope ? kOutside : 0) | (c.steady ? kSteady : 0)));
    }
  }
  for (std::size_t q = 0; q < map.quality_count(); ++q) {
    for (std::size_t i = 0; i < g.curvature_per_m.size(); ++i) {
      for (std::size_t j = 0; j < g.unbalanced_mps2.size(); ++j) {
        const QualityCell& c = map.quality_cell(q, i, j);
        w.f64(c.dq_max);
        w.f64(c.unloading_max);
        w.u8(static_cast<std::uint8_t>((c.wheel_lift ? kLift : 0) | (c.reset ? kReset : 0) |
                                       (c.outside_envelope ? kOutside : 0)));
      }
    }
  }
  frame::write_header(kFormat, out, total - kMapHeaderBytes, inputs_hash);
  return total;
}

namespace {

// The axes, the grid's settings and the number of classes, which together give the payload's length.
FormatStatus read_grid(le::Reader& r, std::size_t payload_length, CurvingMapGrid& g, std::uint32_t& classes) {
  const std::uint32_t nk = r.u32();
  if (nk > CurvingMapGrid::kMaxCurvatures) return FormatStatus::bad_grid;
  for (std::uint32_t i = 0; i < nk; ++i) g.curvature_per_m.push_back(r.f64());
  const std::uint32_t na = r.u32();
  if (na > CurvingMapGrid::kMaxAccelerations) return FormatStatus::bad_grid;
  for (std::uint32_t j = 0; j < na; ++j) g.unbalanced_mps2.push_back(r.f64());
  for (double CurvingMapGrid::*s : kCurvingMapGridSettings) g.*s = r.f64();
  classes = r.u32();
  if (r.short_) return FormatStatus::truncated;
  if (classes > CurvingMap::kMaxQualityClasses) return FormatStatus::bad_quality_class;
  if (g.invalid_reason()[0] != '\0' || payload_size(g, classes) != payload_length) return FormatStatus::bad_grid;
  return FormatStatus::ok;
}

FormatStatus read_quality_classes(le::Reader& r, std::uint32_t classes, CurvingMap& map) {
  for (std::uint32_t q = 0; q < classes; ++q) {
    TrackQualityClass c;
    c.code = r.u8();
    for (char& ch : c.name) ch = static_cast<char>(r.u8());
    const std::uint8_t source = r.u8();
    c.source = static_cast<QualitySource>(source);
    c.first_seed = r.u64();
    c.seeds = r.u32();
    c.sections_per_run = r.u32();
    c.source_hash = r.u64();
    for (double QualityStatistics::*s : kQualityStatisticsSettings) c.statistics.*s = r.f64();
    // A class the map cannot use is refused whole: a look-up would otherwise answer for a class
    // that is not what its name says (a duplicate code would hide the second one).
    if (source > static_cast<std::uint8_t>(QualitySource::measured) || !usable(c) || !map.add_quality_class(c))
      return FormatStatus::bad_quality_class;
  }
  return FormatStatus::ok;
}

FormatStatus read_cells(le::Reader& r, std::size_t nk, std::size_t na, CurvingMap& map) {
  for (std::size_t i = 0; i < nk; ++i) {
    for (std::size_t j = 0; j < na; ++j) {
      CurvingCell& c = map.cell(i, j);
      c.dq_max = r.f64();
      c.unloading_max = r.f64();
      c.speed_mps = r.f64();
      c.cant_rad = r.f64();
      c.run_s = r.f64();
      const std::uint8_t f = r.u8();
      // What the map says is used as it is: a NaN would make every comparison false (a silent
      // "below caution"), a bit the format does not define would be dropped.
      if (!std::isfinite(c.dq_max) || !std::isfinite(c.unloading_max) || !std::isfinite(c.speed_mps) ||
          !std::isfinite(c.cant_rad) || !std::isfinite(c.run_s) || (f & ~(kLift | kReset | kOutside | kSteady)) != 0)
        return FormatStatus::bad_cell;
      c.wheel_lift = (f & kLift) != 0;
      c.reset = (f & kReset) != 0;
      c.outside_envelope = (f & kOutside) != 0;
      c.steady = (f & kSteady) != 0;
    }
  }
  return FormatStatus::ok;
}

// A row's operating speeds never decrease along a (cell_operating_point; at the speed cap the
// fixed point on the cant leaves differences of rounding, 1e-9 of the speed at most): the look-up
// by speed relies on it, so a map whose do is not one the builder wrote.
FormatStatus check_row_speeds(const CurvingMap& map, std::size_t nk, std::size_t na) {
  for (std::size_t i = 0; i < nk; ++i) {
    for (std::size_t j = 1; j < na; ++j) {
      if (map.cell(i, j).speed_mps < map.cell(i, j - 1).speed_mps * (1.0 - 1e-9)) return FormatStatus::bad_cell;
    }
  }
  return FormatStatus::ok;
}

FormatStatus read_quality_cells(le::Reader& r, std::uint32_t classes, std::size_t nk, std::size_t na, CurvingMap& map) {
  for (std::uint32_t q = 0; q < classes; ++q) {
    for (std::size_t i = 0; i < nk; ++i) {
      for (std::size_t j = 0; j < na; ++j) {
        QualityCell& c = map.quality_cell(q, i, j);
        c.dq_max = r.f64();
        c.unloading_max = r.f64();
        const std::uint8_t f = r.u8();
        if (!std::isfinite(c.dq_max) || !std::isfinite(c.unloading_max) || (f & ~(kLift | kReset | kOutside)) != 0)
          return FormatStatus::bad_cell;
        c.wheel_lift = (f & kLift) != 0;
        c.reset = (f & kReset) != 0;
        c.outside_envelope = (f & kOutside) != 0;
      }
    }
  }
  return FormatStatus::ok;
}

// The payload after its grid: the classes, the steady cells, their rows' order, the classes' cells.
FormatStatus read_contents(le::Reader& r, std::uint32_t classes, std::size_t nk, std::size_t na, CurvingMap& map) {
  if (const FormatStatus s = read_quality_classes(r, classes, map); s != FormatStatus::ok) return s;
  if (const FormatStatus s = read_cells(r, nk, na, map); s != FormatStatus::ok) return s;
  if (const FormatStatus s = check_row_speeds(map, nk, na); s != FormatStatus::ok) return s;
  if (const FormatStatus s = read_quality_cells(r, classes, nk, na, map); s != FormatStatus::ok) return s;
  return r.short_ ? FormatStatus::truncated : FormatStatus::ok;
}

}  // namespace

FormatStatus parse_curving_map(const std::uint8_t* bytes, std::size_t size, CurvingMap& map, MapHeader& header) {
  map.clear();
  frame::Header h;
  const frame::Status framing = frame::read_header(kFormat, bytes, size, h);
  header = MapHeader{h.version, h.payload_length, h.inputs_hash, h.content_hash, h.payload_hash};
  if (framing != frame::Status::ok) return framing;
  const auto payload_length = static_cast<std::size_t>(header.payload_length);
  le::Reader r{bytes + kMapHeaderBytes, bytes + kMapHeaderBytes + payload_length};
  CurvingMapGrid g;
  std::uint32_t classes = 0;
  if (const FormatStatus s = read_grid(r, payload_length, g, classes); s != FormatStatus::ok) return s;
  map.set_grid(g);
  const FormatStatus s = read_contents(r, classes, g.curvature_per_m.size(), g.unbalanced_mps2.size(), map);
  if (s != FormatStatus::ok) map.clear();
  return s;
}

}  // namespace derail::monitor
