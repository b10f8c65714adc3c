#pragma once
// Track quality classes: what the curving map's estimated maxima were computed over, and what the
// monitor is told the track it is on is like (the line's class in the configuration, a section's
// class from the bus). A class is a code (one byte, the same on the bus, in the map file and in
// DerailmentStatus) and a name (in the configuration and in files):
//   0 ideal        no irregularity: the map's steady values
//   1 german-low   the German high-speed spectrum, low interference (good track)
//   2 german-high  the same, high interference (poorer track)
//   16 ... 31      classes a map was built with from measured irregularity files, named by the map
// Plain data, no heap: the map holds its classes' definitions (TrackQualityClass) and the monitor
// looks them up by code or name.
#include <array>
#include <cstddef>
#include <cstdint>

namespace derail::monitor {

using TrackQualityCode = std::uint8_t;

inline constexpr TrackQualityCode kQualityIdeal = 0;
inline constexpr TrackQualityCode kQualityGermanLow = 1;
inline constexpr TrackQualityCode kQualityGermanHigh = 2;
inline constexpr TrackQualityCode kQualityMeasuredFirst = 16;
inline constexpr TrackQualityCode kQualityMeasuredLast = 31;

// The class the monitor assumes when neither the configuration nor the bus names one: a real track
// of good quality, never the ideal one.
inline constexpr TrackQualityCode kDefaultTrackQuality = kQualityGermanLow;

inline constexpr std::size_t kQualityNameBytes = 16;  // NUL-padded; at most 15 characters
using QualityName = std::array<char, kQualityNameBytes>;

// "ideal", "german-low", "german-high" for the built-in codes; nullptr for any other.
const char* builtin_quality_name(TrackQualityCode code);
// A code that can name a class at all (built-in or measured range).
constexpr bool valid_quality_code(TrackQualityCode code) {
  return code <= kQualityGermanHigh || (code >= kQualityMeasuredFirst && code <= kQualityMeasuredLast);
}

// How a class's estimated maxima were obtained (EN 14363's statistical processing, as far as a
// map's purpose allows; docs/criteria.md 7.1): per cell, runs over irregular track of the class, cut
// into sections; per section the upper percentile of each processed quantity (2 m mean Y/Q of the
// worst wheel, unloading); the estimated maximum is the sections' mean plus k standard deviations.
struct QualityStatistics {
  double section_m = 250.0;   // EN 14363's sections are 100-500 m
  double percentile = 99.85;  // per section, as EN 14363 takes it
  double k_sigma = 3.0;       // estimated maximum = mean + k_sigma * standard deviation
  double lead_in_m = 100.0;   // the irregularity ramps in over this distance, after the curve entry
  double settle_m = 50.0;     // then this much before the first section
};

enum class QualitySource : std::uint8_t { spectrum = 0, measured = 1 };

// One class as a map holds it: what it is and how its values were computed (all of it goes into
// the map's identity hash).
struct TrackQualityClass {
  TrackQualityCode code = kQualityGermanLow;
  QualityName name{};
  QualitySource source = QualitySource::spectrum;
  std::uint64_t first_seed = 0;  // spectrum: seeds first_seed ... first_seed + seeds - 1
  std::uint32_t seeds = 0;       // spectrum: runs (one generated track each); measured: 1
  std::uint32_t sections_per_run = 0;
  std::uint64_t source_hash = 0;  // measured: FNV-1a of the samples; spectrum: 0
  QualityStatistics statistics{};
};

// The class definitions' scalar statistics settings, in a fixed order (map format and identity).
inline constexpr std::array<double QualityStatistics::*, 5> kQualityStatisticsSettings{
    &QualityStatistics::section_m, &QualityStatistics::percentile, &QualityStatistics::k_sigma,
    &QualityStatistics::lead_in_m, &QualityStatistics::settle_m};

// Every field of a class definition once, in the map format's order, to a visitor with
// u8 / u32 / u64 / f64 members: the map writer and the map's identity hash walk the same list.
template <class Visitor>
void visit_fields(const TrackQualityClass& c, Visitor& v) {
  v.u8(c.code);
  for (char ch : c.name) v.u8(static_cast<std::uint8_t>(ch));
  v.u8(static_cast<std::uint8_t>(c.source));
  v.u64(c.first_seed);
  v.u32(c.seeds);
  v.u32(c.sections_per_run);
  v.u64(c.source_hash);
  for (double QualityStatistics::*s : kQualityStatisticsSettings) v.f64(c.statistics.*s);
}

// Copies a name (at most 15 characters are kept) into a QualityName.
QualityName make_quality_name(const char* name);
// Equal names (a NUL-terminated string against a stored one).
bool quality_name_equals(const QualityName& stored, const char* name);

}  // namespace derail::monitor
