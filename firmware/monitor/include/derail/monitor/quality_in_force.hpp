#pragma once
// The track quality class in force (docs/criteria.md 7.5): which of the curving map's values the
// prediction ahead and the driver advisory look up. Before any TrackQuality frame it is the
// configured class ([track] quality); from the tick one is received, the received class, until
// another is received. A received class the map does not hold (or a byte that is no class code) is
// an input error: flagged (DS_Flags bit 9, QF_NotHeld), counted, and the look-ups use the envelope
// (the most severe held class, cell by cell: CurvingMap::pick) until a held class is received.
// Without a map (prediction off) nothing is looked up; only a byte that is no class code is an
// error then. Plain data, no heap.
#include <cstdint>

#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/track_quality.hpp"

namespace derail::monitor {

// The code reported for a configured measured class when no map is loaded to name its code.
inline constexpr TrackQualityCode kQualityUnresolved = 0xFF;

// A class name as the configuration and the settings block carry it (NUL-padded); constexpr, so
// that settings can default to it.
constexpr QualityName quality_name_literal(const char* name) {
  QualityName n{};
  for (std::size_t i = 0; i + 1 < kQualityNameBytes && name[i] != '\0'; ++i) n[i] = name[i];
  return n;
}
inline constexpr QualityName kDefaultTrackQualityName = quality_name_literal("german-low");

// 1 ... 15 printable characters without spaces, NUL-padded to the end: a name a map can hold.
bool valid_quality_name(const QualityName& name);
// The built-in class of that name (ideal, german-low, german-high), or -1.
int builtin_quality_code(const char* name);

class QualityInForce {
 public:
  // `map` may be null (prediction off); it must outlive this object. The configured class is
  // looked up in the map; a class it does not hold (the start-up check refuses such a
  // configuration) is treated as not held, never as ideal.
  QualityInForce(const CurvingMap* map, const QualityName& configured);

  // An accepted TrackQuality frame: its class is in force from now on.
  void on_received(TrackQualityCode code);

  TrackQualityCode code() const { return code_; }
  bool from_bus() const { return from_bus_; }
  bool not_held() const { return not_held_; }
  // The values the look-ups use (ideal without a map: nothing is looked up then).
  QualityPick pick() const { return pick_; }
  // TrackQuality frames received with a class not held (or no class code), since start.
  std::uint64_t not_held_frames() const { return not_held_frames_; }
  // The class's name: the map's for a held class, the built-in name of a built-in code, else
  // nullptr (a measured class the map does not hold, or no class code).
  const char* name() const;

 private:
  void set(TrackQualityCode code, bool held);

  const CurvingMap* map_;
  QualityName configured_name_{};
  TrackQualityCode code_ = kDefaultTrackQuality;
  bool from_bus_ = false;
  bool not_held_ = false;
  QualityPick pick_ = QualityPick::ideal();
  std::uint64_t not_held_frames_ = 0;
};

}  // namespace derail::monitor
