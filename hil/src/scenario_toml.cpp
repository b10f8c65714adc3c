#include "derail/hil/scenario_toml.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "derail/can/frame_set.hpp"
#include "derail/hil/input_generator.hpp"
#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/criterion.hpp"
#include "derail/monitor/status_flags.hpp"
#include "derail/toml_reader/toml_reader.hpp"

namespace derail::hil {
namespace {

// Arrays of a scenario ([[route]], [[fault]], each [[expect.*]], speed.points): at most this many
// entries. The generator looks each frame's speed, route and faults up by a scan, so the counts
// bound its time (a real scenario has a handful of each).
constexpr std::size_t kMaxArrayEntries = 1000;

// The project's TOML reader (file, key and reason in every error; first failure kept) with the
// two shapes scenarios add: arrays of tables ([[route]], [[expect.level]], ...) and optional numbers.
class Reader : public toml_reader::TomlReader {
 public:
  using toml_reader::TomlReader::TomlReader;

  bool optional_number(const toml::table& t, std::string_view prefix, std::string_view key, std::optional<double>& out,
                       double lo, double hi) {
    if (!t.contains(key)) return true;
    double v = 0.0;
    if (!number(t, prefix, key, v, lo, hi)) return false;
    out = v;
    return true;
  }

  // An array of tables (or absent); each element must be a table.
  bool tables(const toml::table& t, std::string_view prefix, std::string_view key,
              std::vector<const toml::table*>& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return true;
    const std::string name = key_name(prefix, key);
    const toml::array* a = n->as_array();
    if (a == nullptr) return fail(name, fmt::format("must be an array of tables ([[{}]])", name));
    if (a->size() > kMaxArrayEntries)
      return fail(name, fmt::format("{} tables, at most {}", a->size(), kMaxArrayEntries));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table* e = (*a)[i].as_table();
      if (e == nullptr) return fail(fmt::format("{}[{}]", name, i), "must be a table");
      out.push_back(e);
    }
    return true;
  }
};

std::string reason_names() {
  std::string names;
  for (const monitor::AlertReason r : monitor::kAlertReasons) {
    if (!names.empty()) names += r == monitor::kAlertReasons.back() ? " or " : ", ";
    names += monitor::to_string(r);
  }
  return names;
}

std::optional<std::uint16_t> parse_flag(std::string_view s) {
  namespace f = monitor::status_flag;
  static constexpr std::pair<std::string_view, std::uint16_t> kFlags[] = {
      {"speed_input_stale", f::speed_input_stale},
      {"track_input_stale", f::track_input_stale},
      {"frames_rejected_last_second", f::frames_rejected_last_second},
      {"model_reset", f::model_reset},
      {"wheel_lift", f::wheel_lift},
      {"flange_contact", f::flange_contact},
      {"can_error_passive_or_bus_off", f::can_error_passive_or_bus_off},
      {"dds_input_lost", f::dds_input_lost},
      {"tick_overrun", f::tick_overrun},
      {"track_quality_not_held", f::track_quality_not_held},
  };
  for (const auto& [name, bit] : kFlags) {
    if (name == s) return bit;
  }
  return std::nullopt;
}

// An input message by its frame-set name ("VehicleMotion", ...).
std::optional<can::MessageId> parse_message(std::string_view s) {
  for (can::MessageId m : can::kCyclicInputMessages)
    if (can::message(m).name == s) return m;
  return std::nullopt;
}

std::optional<FaultKind> parse_fault_kind(std::string_view s) {
  for (int k = 0; k <= static_cast<int>(FaultKind::iface_up); ++k) {
    const auto kind = static_cast<FaultKind>(k);
    if (to_string(kind) == s) return kind;
  }
  return std::nullopt;
}

bool message_fault(FaultKind k) {
  return k == FaultKind::drop || k == FaultKind::crc || k == FaultKind::freeze_counter ||
         k == FaultKind::jump_counter || k == FaultKind::stale || k == FaultKind::out_of_range;
}

constexpr double kMaxTime_s = 1e6;  // times of faults and expectations (past duration_s: never)
// duration_s: a scenario runs in real time on the bus (`derail-hil run`), and is generated in
// memory (input_generator.hpp, kMaxGeneratedFrames): an hour at most.
constexpr double kMaxDuration_s = 3600.0;
// rate_hz of a storm (crc, unknown_ids): 0 (none) or at least this; a slower "storm" is a fault
// of a frame every 100 s, and a vanishing rate would overflow the storm's period.
constexpr double kMinStormRate_hz = 0.01;

class ScenarioParser {
 public:
  ScenarioParser(Reader& r, Scenario& s) : r_(r), s_(s) {}

  bool parse(const toml::table& root, const std::string& source_name) {
    if (!r_.only(root, "",
                 {"name", "description", "duration_s", "monitor_config", "monitor", "rates", "jitter_ms", "seed",
                  "transport", "interface", "route", "speed", "irregularity", "fault", "pair", "expect"})) {
      return false;
    }
    const std::string stem = std::filesystem::path(source_name).stem().string();
    s_.name = stem;
    if (!r_.string(root, "", "name", s_.name) || !r_.string(root, "", "description", s_.description)) return false;
    if (s_.name.empty()) return r_.fail("name", "must not be empty");
    if (s_.name != stem) {
      return r_.fail("name",
                     fmt::format("'{}' differs from the file name '{}' (recordings and goldens are NAME.in.log / "
                                 "NAME.out.log next to NAME.toml)",
                                 s_.name, stem));
    }
    if (!r_.require(root, "", "duration_s") || !r_.number(root, "", "duration_s", s_.duration_s, 0.1, kMaxDuration_s))
      return false;
    if (!r_.string(root, "", "monitor_config", s_.monitor_config)) return false;
    if (!s_.monitor_config.empty() && std::filesystem::path(s_.monitor_config).is_relative()) {
      s_.monitor_config =
          (std::filesystem::path(source_name).parent_path() / s_.monitor_config).lexically_normal().string();
    }
    if (const toml::node* m = root.get("monitor")) {
      const toml::table* t = m->as_table();
      if (t == nullptr) return r_.fail("monitor", "must be a table of monitor configuration overrides");
      std::ostringstream text;
      text << *t << '\n';
      s_.monitor_inline = text.str();
    }
    if (!rates(root) || !r_.number(root, "", "jitter_ms", s_.jitter_ms, 0.0, 1000.0)) return false;
    std::int64_t seed = 1;
    if (!r_.integer(root, "", "seed", seed, 0, std::numeric_limits<std::int64_t>::max())) return false;
    s_.seed = static_cast<std::uint64_t>(seed);
    std::string transport = "can";
    if (!r_.string(root, "", "transport", transport)) return false;
    if (transport == "can") {
      s_.transport = Transport::can;
    } else if (transport == "dds") {
      s_.transport = Transport::dds;
    } else {
      return r_.fail("transport", fmt::format("'{}' is not can or dds", transport));
    }
    if (!r_.string(root, "", "interface", s_.interface_name)) return false;
    if (s_.interface_name.empty() || s_.interface_name.size() > 15)
      return r_.fail("interface", "must be 1..15 characters");
    return route(root) && speed(root) && irregularity(root) && faults(root) && pair(root) && frame_budget() &&
           expectations(root);
  }

 private:
  bool pair(const toml::table& root) {
    const toml::table* t = r_.section(root, "pair");
    if (t == nullptr) return true;
    PairSpec p;
    std::string fault = "none";
    if (!r_.only(*t, "pair", {"fault", "at_s", "to_s"}) || !r_.string(*t, "pair", "fault", fault) ||
        !window(*t, "pair", "at_s", "to_s", p.at_s, p.to_s))
      return false;
    if (fault == "none") {
      p.fault = PairFault::none;
    } else if (fault == "checker_loses_input") {
      p.fault = PairFault::checker_loses_input;
    } else if (fault == "checker_loses_records") {
      p.fault = PairFault::checker_loses_records;
    } else {
      return r_.fail("pair.fault",
                     fmt::format("'{}' is not none, checker_loses_input or checker_loses_records", fault));
    }
    s_.pair = p;
    return true;
  }

  bool rates(const toml::table& root) {
    const toml::table* t = r_.section(root, "rates");
    if (t == nullptr) return r_.ok();
    return r_.only(*t, "rates", {"vehicle_motion_hz", "track_geometry_hz", "track_preview_hz"}) &&
           r_.number(*t, "rates", "vehicle_motion_hz", s_.rates.vehicle_motion_hz, 1.0, 1000.0) &&
           r_.number(*t, "rates", "track_geometry_hz", s_.rates.track_geometry_hz, 1.0, 1000.0) &&
           r_.number(*t, "rates", "track_preview_hz", s_.rates.track_preview_hz, 0.5, 1000.0);
  }

  bool route(const toml::table& root) {
    std::vector<const toml::table*> segs;
    if (!r_.tables(root, "", "route", segs)) return false;
    if (segs.empty()) return r_.fail("route", "missing: at least one [[route]] segment");
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const std::string p = fmt::format("route[{}]", i);
      const toml::table& t = *segs[i];
      RouteSegment seg;
      std::string direction = "left";
      if (!r_.only(t, p, {"length_m", "radius_m", "direction", "cant_mm", "entry_transition_m", "exit_transition_m"}) ||
          !r_.require(t, p, "length_m") || !r_.number(t, p, "length_m", seg.length_m, 1.0, 1e7) ||
          !r_.number(t, p, "radius_m", seg.radius_m, 0.0, 1e7) || !r_.string(t, p, "direction", direction) ||
          !r_.number(t, p, "cant_mm", seg.cant_mm, 0.0, 250.0) ||
          !r_.number(t, p, "entry_transition_m", seg.entry_transition_m, 0.0, 1e5) ||
          !r_.number(t, p, "exit_transition_m", seg.exit_transition_m, 0.0, 1e5)) {
        return false;
      }
      if (seg.radius_m != 0.0 && seg.radius_m < 100.0)
        return r_.fail(p + ".radius_m", "must be 0 (straight) or >= 100 m");
      if (direction != "left" && direction != "right") {
        return r_.fail(p + ".direction", fmt::format("'{}' is not left or right", direction));
      }
      seg.left = direction == "left";
      if (seg.entry_transition_m + seg.exit_transition_m > seg.length_m) {
        return r_.fail(p + ".entry_transition_m", "entry + exit transitions are longer than the segment");
      }
      if (i == 0 && seg.entry_transition_m > 0.0)
        return r_.fail(p + ".entry_transition_m", "the first segment has no entry");
      s_.route.push_back(seg);
    }
    return true;
  }

  bool speed(const toml::table& root) {
    if (!root.contains("speed")) return r_.fail("speed", "missing: a [speed] table");
    const toml::table* t = r_.section(root, "speed");
    if (t == nullptr) return false;
    if (!r_.only(*t, "speed", {"by", "points", "constant_kmh"})) return false;
    std::string by = "time";
    if (!r_.string(*t, "speed", "by", by)) return false;
    if (by != "time" && by != "distance") return r_.fail("speed.by", fmt::format("'{}' is not time or distance", by));
    s_.speed.by_distance = by == "distance";
    if (t->contains("constant_kmh")) {
      if (t->contains("points")) return r_.fail("speed.constant_kmh", "give either constant_kmh or points");
      SpeedPoint p;
      if (!r_.number(*t, "speed", "constant_kmh", p.speed_kmh, 0.0, 650.0)) return false;
      s_.speed.points.push_back(p);
      return true;
    }
    const toml::node* pn = t->get("points");
    if (pn == nullptr) return r_.fail("speed.points", "missing: points = [[at, speed_kmh], ...] or constant_kmh");
    const toml::array* a = pn->as_array();
    if (a == nullptr || a->empty())
      return r_.fail("speed.points", "must be a non-empty array of [at, speed_kmh] pairs");
    if (a->size() > kMaxArrayEntries) {
      return r_.fail("speed.points", fmt::format("{} points, at most {}", a->size(), kMaxArrayEntries));
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = fmt::format("speed.points[{}]", i);
      const toml::array* pair = (*a)[i].as_array();
      const bool two = pair != nullptr && pair->size() == 2;
      const std::optional<double> at = two ? toml_reader::toml_number((*pair)[0]) : std::nullopt;
      const std::optional<double> speed_kmh = two ? toml_reader::toml_number((*pair)[1]) : std::nullopt;
      if (!at || !speed_kmh) return r_.fail(key, "must be a pair of numbers [at, speed_kmh]");
      SpeedPoint p{*at, *speed_kmh};
      if (!std::isfinite(p.at) || p.at < 0.0) return r_.fail(key, "the time/distance must be >= 0");
      if (!std::isfinite(p.speed_kmh) || p.speed_kmh < 0.0 || p.speed_kmh > 650.0) {
        return r_.fail(key, "the speed must be in [0, 650] km/h");
      }
      if (!s_.speed.points.empty() && p.at <= s_.speed.points.back().at) {
        return r_.fail(key, "points must be in strictly increasing time/distance");
      }
      s_.speed.points.push_back(p);
    }
    return true;
  }

  bool irregularity(const toml::table& root) {
    const toml::table* t = r_.section(root, "irregularity");
    if (t == nullptr) return r_.ok();
    IrregularitySpec spec;
    std::int64_t seed = 1;
    if (!r_.only(*t, "irregularity", {"spectrum", "seed"}) || !r_.require(*t, "irregularity", "spectrum") ||
        !r_.string(*t, "irregularity", "spectrum", spec.spectrum) ||
        !r_.integer(*t, "irregularity", "seed", seed, 0, std::numeric_limits<std::int64_t>::max())) {
      return false;
    }
    if (spec.spectrum != "german-low" && spec.spectrum != "german-high") {
      return r_.fail("irregularity.spectrum", fmt::format("'{}' is not german-low or german-high", spec.spectrum));
    }
    spec.seed = static_cast<std::uint64_t>(seed);
    s_.irregularity = spec;
    return true;
  }

  bool window(const toml::table& t, const std::string& p, const char* from, const char* to, double& from_s,
              double& to_s) {
    to_s = s_.duration_s;
    if (!r_.number(t, p, from, from_s, 0.0, kMaxTime_s) || !r_.number(t, p, to, to_s, 0.0, kMaxTime_s)) return false;
    if (to_s < from_s)
      return r_.fail(Reader::key_name(p, to), fmt::format("{} s is before {} = {} s", to_s, from, from_s));
    return true;
  }

  bool faults(const toml::table& root) {
    std::vector<const toml::table*> list;
    if (!r_.tables(root, "", "fault", list)) return false;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string p = fmt::format("fault[{}]", i);
      const toml::table& t = *list[i];
      Fault f;
      std::string kind;
      if (!r_.only(t, p,
                   {"kind", "message", "start_s", "end_s", "every_n", "rate_hz", "jump", "signal", "raw", "ids"}) ||
          !r_.require(t, p, "kind") || !r_.string(t, p, "kind", kind)) {
        return false;
      }
      const auto k = parse_fault_kind(kind);
      if (!k) {
        return r_.fail(p + ".kind",
                       fmt::format("'{}' is not one of drop, crc, freeze_counter, jump_counter, stale, "
                                   "out_of_range, unknown_ids, bus_off, error_passive, restart, iface_down, "
                                   "iface_up",
                                   kind));
      }
      f.kind = *k;
      if (!r_.require(t, p, "start_s") || !r_.number(t, p, "start_s", f.start_s, 0.0, kMaxTime_s)) return false;
      f.end_s = kForever_s;
      if (!r_.number(t, p, "end_s", f.end_s, 0.0, kMaxTime_s)) return false;
      if (f.end_s < f.start_s) return r_.fail(p + ".end_s", "is before start_s");
      if (!messages(t, p, f)) return false;
      std::int64_t every = 1, jump = 5;
      if (!r_.integer(t, p, "every_n", every, 1, 1000) || !r_.integer(t, p, "jump", jump, 1, 15) ||
          !r_.number(t, p, "rate_hz", f.rate_hz, 0.0, 100000.0)) {
        return false;
      }
      if (f.rate_hz != 0.0 && f.rate_hz < kMinStormRate_hz) {
        return r_.fail(p + ".rate_hz",
                       fmt::format("{} Hz: must be 0 (none) or at least {} Hz", f.rate_hz, kMinStormRate_hz));
      }
      f.every_n = static_cast<int>(every);
      f.jump = static_cast<int>(jump);
      if (f.kind == FaultKind::unknown_ids) {
        if (f.rate_hz <= 0.0) return r_.fail(p + ".rate_hz", "unknown_ids needs rate_hz > 0");
        if (!std::isfinite(f.end_s)) return r_.fail(p + ".end_s", "unknown_ids needs an end_s");
        if (!ids(t, p, f)) return false;
      }
      if (f.kind == FaultKind::crc && f.rate_hz > 0.0 && !std::isfinite(f.end_s)) {
        return r_.fail(p + ".end_s", "a crc storm (rate_hz) needs an end_s");
      }
      if (f.kind == FaultKind::out_of_range && !signal(t, p, f)) return false;
      s_.faults.push_back(std::move(f));
    }
    return true;
  }

  // The frames the scenario would generate, within kMaxGeneratedFrames (input_generator.hpp):
  // the periodic ones name duration_s, a storm that takes it over the limit its rate_hz.
  bool frame_budget() {
    std::uint64_t n = periodic_frame_bound(s_);
    const auto over = [&](std::uint64_t frames) {
      return fmt::format("{} frames, more than the {} a scenario may generate (a scenario is generated in memory)",
                         frames, kMaxGeneratedFrames);
    };
    if (n > kMaxGeneratedFrames) {
      return r_.fail("duration_s", fmt::format("{} s at these rates gives {}", s_.duration_s, over(n)));
    }
    for (std::size_t i = 0; i < s_.faults.size(); ++i) {
      const std::uint64_t storm = storm_frame_bound(s_, s_.faults[i]);
      n = storm > kMaxGeneratedFrames ? storm : n + storm + 1;
      if (n > kMaxGeneratedFrames) {
        return r_.fail(
            fmt::format("fault[{}].rate_hz", i),
            fmt::format("{} Hz from {} s: the scenario gives {}", s_.faults[i].rate_hz, s_.faults[i].start_s, over(n)));
      }
    }
    return true;
  }

  bool messages(const toml::table& t, const std::string& p, Fault& f) {
    const toml::node* n = t.get("message");
    if (!message_fault(f.kind)) {
      return n == nullptr ? true : r_.fail(p + ".message", fmt::format("{} takes no message", to_string(f.kind)));
    }
    if (n == nullptr)
      return r_.fail(p + ".message",
                     fmt::format("missing: {} needs message = \"VehicleMotion\" or a list", to_string(f.kind)));
    std::vector<std::string> names;
    if (n->is_string()) {
      names.push_back(n->value<std::string>().value_or(""));
    } else if (const toml::array* a = n->as_array()) {
      for (const auto& e : *a) {
        if (!e.is_string()) return r_.fail(p + ".message", "must be a string or an array of strings");
        names.push_back(e.value<std::string>().value_or(""));
      }
    } else {
      return r_.fail(p + ".message", "must be a string or an array of strings");
    }
    for (const std::string& name : names) {
      const auto m = parse_message(name);
      if (!m)
        return r_.fail(p + ".message", fmt::format("'{}' is not VehicleMotion, TrackGeometry or TrackPreview", name));
      f.messages.push_back(*m);
    }
    if (f.messages.empty()) return r_.fail(p + ".message", "names no message");
    return true;
  }

  bool ids(const toml::table& t, const std::string& p, Fault& f) {
    const toml::node* n = t.get("ids");
    if (n == nullptr) {
      f.ids = {0x300};
      return true;
    }
    const toml::array* a = n->as_array();
    if (a == nullptr || a->empty()) return r_.fail(p + ".ids", "must be a non-empty array of 11-bit ids");
    for (const auto& e : *a) {
      const std::int64_t id = e.value<std::int64_t>().value_or(-1);
      if (!e.is_integer() || id < 0 || id > 0x7FF) return r_.fail(p + ".ids", "every id must be an integer 0..0x7FF");
      for (const auto& m : can::kFrameSet) {
        if (m.id == static_cast<std::uint32_t>(id)) {
          return r_.fail(p + ".ids", fmt::format("0x{:X} is {} of the frame set, not an unknown id", id, m.name));
        }
      }
      f.ids.push_back(static_cast<std::uint32_t>(id));
    }
    return true;
  }

  bool signal(const toml::table& t, const std::string& p, Fault& f) {
    if (!r_.require(t, p, "signal") || !r_.string(t, p, "signal", f.signal)) return false;
    if (f.messages.size() != 1) return r_.fail(p + ".message", "out_of_range takes exactly one message");
    const auto id = static_cast<std::uint32_t>(f.messages.front());
    for (const auto& m : can::kFrameSet) {
      if (m.id != id) continue;
      for (const auto& sig : m.signals) {
        if (sig.name != f.signal) continue;
        if (sig.role != can::SignalRole::data) return r_.fail(p + ".signal", "must be a data signal, not an E2E field");
        std::int64_t raw = sig.field_max();
        if (!r_.integer(t, p, "raw", raw, sig.field_min(), sig.field_max())) return false;
        f.raw = raw;
        return true;
      }
      return r_.fail(p + ".signal", fmt::format("'{}' is not a signal of {}", f.signal, m.name));
    }
    return r_.fail(p + ".message", "not in the frame set");
  }

  bool expectations(const toml::table& root) {
    const toml::table* e = r_.section(root, "expect");
    if (e == nullptr) return r_.ok();
    if (!r_.only(*e, "expect", {"level", "max_level", "dq_max", "flag", "safe_speed", "period", "criterion"}))
      return false;
    return levels(*e) && max_levels(*e) && dq(*e) && flags(*e) && safe_speeds(*e) && periods(*e) && criteria(*e);
  }

  // A required level name.
  bool level_of(const toml::table& t, const std::string& p, monitor::AlertLevel& out, const char* key = "level") {
    std::string s;
    if (!r_.require(t, p, key) || !r_.string(t, p, key, s)) return false;
    const auto l = monitor::alert_level_from_string(s);
    if (!l)
      return r_.fail(Reader::key_name(p, key), fmt::format("'{}' is not normal, caution, warning or critical", s));
    out = *l;
    return true;
  }

  // Every [[expect.KIND]] table: only the known keys (name and offline_only among them), those
  // two read here, the rest by read(table, key prefix "expect.KIND[i]", i, x).
  template <class X, class Read>
  bool each(const toml::table& e, std::string_view kind, std::initializer_list<std::string_view> known,
            std::vector<X>& into, Read read) {
    std::vector<const toml::table*> list;
    if (!r_.tables(e, "expect", kind, list)) return false;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string p = fmt::format("expect.{}[{}]", kind, i);
      const toml::table& t = *list[i];
      X x;
      if (!r_.only(t, p, known) || !r_.string(t, p, "name", x.name) ||
          !r_.boolean(t, p, "offline_only", x.offline_only) || !read(t, p, i, x)) {
        return false;
      }
      into.push_back(std::move(x));
    }
    return true;
  }

  bool levels(const toml::table& e) {
    return each(e, "level", {"name", "level", "from_s", "earliest_s", "latest_s", "reason", "offline_only"},
                s_.expect.level, [&](const toml::table& t, const std::string& p, std::size_t i, LevelReached& x) {
                  x.latest_s = s_.duration_s;
                  std::string reason;
                  if (!level_of(t, p, x.level) || !window(t, p, "earliest_s", "latest_s", x.earliest_s, x.latest_s) ||
                      !r_.number(t, p, "from_s", x.from_s, 0.0, kMaxTime_s) || !r_.string(t, p, "reason", reason)) {
                    return false;
                  }
                  if (x.from_s > x.latest_s) return r_.fail(p + ".from_s", "is after latest_s");
                  if (x.level == monitor::AlertLevel::normal)
                    return r_.fail(p + ".level", "normal is always reached; use max_level");
                  if (!reason.empty()) {
                    x.reason = monitor::alert_reason_from_string(reason);
                    if (!x.reason) {
                      return r_.fail(p + ".reason", fmt::format("'{}' is not {}", reason, reason_names()));
                    }
                  }
                  if (x.name.empty()) x.name = fmt::format("level[{}] {}", i, monitor::to_string(x.level));
                  return true;
                });
  }

  bool max_levels(const toml::table& e) {
    return each(e, "max_level", {"name", "level", "from_s", "to_s", "live_level", "offline_only"}, s_.expect.max_level,
                [&](const toml::table& t, const std::string& p, std::size_t i, LevelNeverAbove& x) {
                  if (!level_of(t, p, x.level) || !window(t, p, "from_s", "to_s", x.from_s, x.to_s)) return false;
                  if (t.contains("live_level")) {
                    monitor::AlertLevel live = monitor::AlertLevel::normal;
                    if (!level_of(t, p, live, "live_level")) return false;
                    if (live < x.level)
                      return r_.fail(p + ".live_level", "is below level (live bounds may only be looser)");
                    x.live_level = live;
                  }
                  if (x.name.empty()) x.name = fmt::format("max_level[{}] {}", i, monitor::to_string(x.level));
                  return true;
                });
  }

  bool dq(const toml::table& e) {
    return each(e, "dq_max", {"name", "from_s", "to_s", "at_least", "at_most", "offline_only"}, s_.expect.dq_max,
                [&](const toml::table& t, const std::string& p, std::size_t i, DqRange& x) {
                  if (!window(t, p, "from_s", "to_s", x.from_s, x.to_s) ||
                      !r_.optional_number(t, p, "at_least", x.at_least, -4.0, 4.0) ||
                      !r_.optional_number(t, p, "at_most", x.at_most, -4.0, 4.0)) {
                    return false;
                  }
                  if (!x.at_least && !x.at_most) return r_.fail(p, "needs at_least or at_most");
                  if (x.at_least && x.at_most && *x.at_most < *x.at_least)
                    return r_.fail(p + ".at_most", "is below at_least");
                  if (x.name.empty()) x.name = fmt::format("dq_max[{}]", i);
                  return true;
                });
  }

  bool flags(const toml::table& e) {
    return each(e, "flag", {"name", "flag", "present", "from_s", "to_s", "offline_only"}, s_.expect.flag,
                [&](const toml::table& t, const std::string& p, std::size_t i, FlagExpectation& x) {
                  if (!r_.require(t, p, "flag") || !r_.string(t, p, "flag", x.flag) ||
                      !window(t, p, "from_s", "to_s", x.from_s, x.to_s) || !r_.boolean(t, p, "present", x.present)) {
                    return false;
                  }
                  const auto bit = parse_flag(x.flag);
                  if (!bit) {
                    return r_.fail(p + ".flag",
                                   fmt::format("'{}' is not a DS_Flags bit name (messages.hpp status_flag)", x.flag));
                  }
                  x.bit = *bit;
                  if (x.name.empty()) x.name = fmt::format("flag[{}] {}{}", i, x.present ? "" : "no ", x.flag);
                  return true;
                });
  }

  bool safe_speeds(const toml::table& e) {
    return each(e, "safe_speed", {"name", "from_s", "to_s", "at_least_kmh", "at_most_kmh", "offline_only"},
                s_.expect.safe_speed,
                [&](const toml::table& t, const std::string& p, std::size_t i, SafeSpeedRange& x) {
                  if (!window(t, p, "from_s", "to_s", x.from_s, x.to_s) ||
                      !r_.number(t, p, "at_least_kmh", x.at_least_kmh, 0.0, 655.35) ||
                      !r_.number(t, p, "at_most_kmh", x.at_most_kmh, 0.0, 655.35)) {
                    return false;
                  }
                  if (x.at_most_kmh < x.at_least_kmh) return r_.fail(p + ".at_most_kmh", "is below at_least_kmh");
                  if (x.name.empty()) x.name = fmt::format("safe_speed[{}]", i);
                  return true;
                });
  }

  bool periods(const toml::table& e) {
    return each(
        e, "period",
        {"name", "from_s", "to_s", "reference_from_s", "reference_to_s", "min_rate_hz", "min_rate_ratio",
         "max_overrun_ratio", "overrun_allowance_per_s", "offline_rate_hz", "offline_rate_tolerance", "offline_only"},
        s_.expect.period, [&](const toml::table& t, const std::string& p, std::size_t i, PeriodKept& x) {
          if (!window(t, p, "from_s", "to_s", x.from_s, x.to_s) || !r_.require(t, p, "reference_from_s") ||
              !r_.require(t, p, "reference_to_s") ||
              !window(t, p, "reference_from_s", "reference_to_s", x.reference_from_s, x.reference_to_s) ||
              !r_.number(t, p, "min_rate_hz", x.min_rate_hz, 0.0, 1000.0) ||
              !r_.number(t, p, "min_rate_ratio", x.min_rate_ratio, 0.0, 1.0) ||
              !r_.number(t, p, "max_overrun_ratio", x.max_overrun_ratio, 0.0, 1000.0) ||
              !r_.number(t, p, "overrun_allowance_per_s", x.overrun_allowance_per_s, 0.0, 1000.0) ||
              !r_.number(t, p, "offline_rate_hz", x.offline_rate_hz, 1.0, 1000.0) ||
              !r_.number(t, p, "offline_rate_tolerance", x.offline_rate_tolerance, 0.0, 0.5)) {
            return false;
          }
          // MonitorHealth comes at 1 Hz: a window of 2 s holds at least two, so the overruns are known.
          if (x.to_s - x.from_s < 2.0) {
            return r_.fail(p + ".to_s", "the window must span at least 2 s (MonitorHealth is 1 Hz)");
          }
          if (x.reference_to_s - x.reference_from_s < 2.0) {
            return r_.fail(p + ".reference_to_s",
                           "the reference window must span at least 2 s (MonitorHealth is 1 Hz)");
          }
          if (x.name.empty()) x.name = fmt::format("period[{}]", i);
          return true;
        });
  }

  bool criteria(const toml::table& e) {
    return each(
        e, "criterion",
        {"name", "criterion", "present", "from_s", "to_s", "earliest_s", "latest_s", "first", "dq_below",
         "offline_only"},
        s_.expect.criterion, [&](const toml::table& t, const std::string& p, std::size_t i, CriterionExpectation& x) {
          std::string name;
          x.latest_s = s_.duration_s;
          if (!r_.require(t, p, "criterion") || !r_.string(t, p, "criterion", name) ||
              !window(t, p, "from_s", "to_s", x.from_s, x.to_s) || !r_.boolean(t, p, "present", x.present) ||
              !window(t, p, "earliest_s", "latest_s", x.earliest_s, x.latest_s) ||
              !r_.boolean(t, p, "first", x.first) || !r_.optional_number(t, p, "dq_below", x.dq_below, 0.0, 4.0)) {
            return false;
          }
          bool known = false;
          std::string names;
          for (const monitor::Criterion c : monitor::kCriteria) {
            names += fmt::format("{}{}", names.empty() ? "" : ", ", monitor::to_string(c));
            if (monitor::to_string(c) == name) {
              x.criterion = c;
              known = true;
            }
          }
          if (!known) return r_.fail(p + ".criterion", fmt::format("'{}' is not one of {}", name, names));
          if (!x.present && (x.first || x.dq_below || t.contains("earliest_s") || t.contains("latest_s")))
            return r_.fail(p + ".present", "first, dq_below, earliest_s and latest_s need present = true");
          if (x.name.empty()) x.name = fmt::format("criterion[{}] {}{}", i, x.present ? "" : "no ", name);
          return true;
        });
  }

  Reader& r_;
  Scenario& s_;
};

ScenarioResult from_parse(const toml_reader::TomlParse& parsed, const std::string& source_name) {
  ScenarioResult result;
  if (!parsed.table) {
    result.error = parsed.error;
    return result;
  }
  Reader reader(source_name);
  result.scenario.source_path = source_name;
  ScenarioParser parser(reader, result.scenario);
  result.ok = parser.parse(*parsed.table, source_name);
  if (!result.ok) result.error = reader.error();
  return result;
}

}  // namespace

ScenarioResult parse_scenario(std::string_view toml_text, const std::string& source_name) {
  return from_parse(toml_reader::parse_toml(toml_text, source_name), source_name);
}

ScenarioResult load_scenario(const std::string& path) { return from_parse(toml_reader::parse_toml_file(path), path); }

}  // namespace derail::hil
