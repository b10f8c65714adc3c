#include "derail/linux_port/monitor_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "derail/files/file_checks.hpp"
#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/channel_pair.hpp"
#include "derail/monitor/criterion.hpp"
#include "derail/toml_reader/toml_reader.hpp"
#include "derail/vehicle_data/vehicle_choice.hpp"

namespace derail::linux_port {
namespace {

struct Reader : toml_reader::TomlReader {
  using toml_reader::TomlReader::TomlReader;

  bool read(const toml::table& root, MonitorConfig& c) {
    if (!only(root, "",
              {"vehicle", "inputs", "track", "processing", "alerts", "criteria", "prediction", "interfaces", "realtime",
               "pair"}))
      return false;
    if (!read_vehicle(root, c) || !ok()) return false;
    return read_inputs(root, c) && read_track(root, c) && read_processing(root, c) && read_alerts(root, c) &&
           read_criteria(root, c) && read_prediction(root, c) && read_interfaces(root, c) && read_realtime(root, c) &&
           read_pair(root, c) && ok();
  }

  bool read_vehicle(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "vehicle")) {
      if (!only(*t, "vehicle", {"set", "variants", "creep", "contact"}) || !string(*t, "vehicle", "set", c.vehicle) ||
          !string(*t, "vehicle", "creep", c.creep) || !string(*t, "vehicle", "contact", c.contact))
        return false;
      if (!c.contact.empty() && c.contact != "profile" && c.contact != "conical")
        return fail("vehicle.contact", "must be \"profile\" or \"conical\"");
      if (const toml::node* v = t->get("variants")) {
        const toml::array* a = v->as_array();
        if (a == nullptr) return fail("vehicle.variants", "must be an array of strings such as \"Kpz=hard\"");
        for (const auto& e : *a) {
          if (!e.is_string()) return fail("vehicle.variants", "must be an array of strings such as \"Kpz=hard\"");
          c.variants.push_back(e.as_string()->get());
        }
      }
    }
    return true;
  }

  bool read_inputs(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "inputs")) {
      if (!only(*t, "inputs", {"speed_stale_s", "geometry_stale_s", "untrusted_after_s"}) ||
          !number(*t, "inputs", "speed_stale_s", c.inputs.speed_stale_s, 0.005, 10.0) ||
          !number(*t, "inputs", "geometry_stale_s", c.inputs.geometry_stale_s, 0.005, 60.0) ||
          !number(*t, "inputs", "untrusted_after_s", c.inputs.untrusted_after_s, 0.005, 600.0))
        return false;
    }
    return true;
  }

  bool read_track(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "track")) {
      if (!only(*t, "track", {"transition_m", "quality"}) ||
          !number(*t, "track", "transition_m", c.track.transition_m, 0.0, 2000.0) ||
          !string(*t, "track", "quality", c.track_quality))
        return false;
      // Whether a map holds it is the set-up's to check (with the map); here: a name a map can hold.
      if (!monitor::valid_quality_name(monitor::make_quality_name(c.track_quality.c_str())) ||
          c.track_quality.size() >= monitor::kQualityNameBytes || c.track_quality.find('\0') != std::string::npos)
        return fail("track.quality",
                    fmt::format("'{}' is not a track quality class name (ideal, german-low, german-high "
                                "or a measured class's: 1 ... 15 printable characters without spaces)",
                                c.track_quality));
    }
    return true;
  }

  bool read_processing(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "processing")) {
      if (!only(*t, "processing", {"mode", "window_m", "min_duration_s"})) return false;
      std::string mode;
      if (!string(*t, "processing", "mode", mode)) return false;
      if (!mode.empty()) {
        const auto m = monitor::DqProcessor::parse(mode);
        if (!m) return fail("processing.mode", fmt::format("'{}' is not \"mean-2m\" or \"duration\"", mode));
        c.processing.mode = *m;
      }
      if (!number(*t, "processing", "window_m", c.processing.window_m, 0.01, 100.0) ||
          !number(*t, "processing", "min_duration_s", c.processing.min_duration_s, 0.005, 5.0))
        return false;
    }
    return true;
  }

  bool read_alerts(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "alerts")) {
      monitor::AlertThresholds& a = c.alerts;
      double angle = 0.0, mu = 0.0;
      if (!only(*t, "alerts",
                {"caution_dq", "warning_dq", "critical_dq", "flange_angle_deg", "friction", "clear_margin", "hold_s",
                 "unloading_caution", "unloading_warning"}) ||
          !number(*t, "alerts", "caution_dq", a.caution_dq, 0.0, 5.0) ||
          !number(*t, "alerts", "warning_dq", a.warning_dq, 0.0, 5.0) ||
          !number(*t, "alerts", "critical_dq", a.critical_dq, 0.0, 5.0) ||
          !number(*t, "alerts", "flange_angle_deg", angle, 30.0, 89.0) ||
          !number(*t, "alerts", "friction", mu, 0.01, 1.0) ||
          !number(*t, "alerts", "clear_margin", a.clear_margin, 0.0, 1.0) ||
          !number(*t, "alerts", "hold_s", a.hold_s, 0.0, 60.0) ||
          !number(*t, "alerts", "unloading_caution", a.unloading_caution, 0.0, 1.0) ||
          !number(*t, "alerts", "unloading_warning", a.unloading_warning, 0.0, 1.0))
        return false;
      if ((t->get("flange_angle_deg") != nullptr) != (t->get("friction") != nullptr))
        return fail("alerts.flange_angle_deg", "set together with alerts.friction (the Nadal limit needs both)");
      if (t->get("flange_angle_deg") != nullptr) {
        a.flange_angle_deg = angle;
        a.friction = mu;
      }
      if (const std::string_view why = monitor::validate(a); !why.empty()) return fail("alerts", why);
    }
    return true;
  }

  bool read_criteria(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "criteria")) {
      monitor::CriteriaConfig& k = c.criteria;
      std::string level;
      if (!only(*t, "criteria",
                {"drivers", "alert_level", "track_shift_alpha", "flange_angle_deg", "fra_friction",
                 "weinstock_friction", "duration_s"}) ||
          !string(*t, "criteria", "alert_level", level) ||
          !number(*t, "criteria", "track_shift_alpha", k.track_shift_alpha, 0.01, 2.0) ||
          !number(*t, "criteria", "flange_angle_deg", k.flange_angle_deg, 30.0, 89.0) ||
          !number(*t, "criteria", "fra_friction", k.fra_friction, 0.0, 1.0) ||
          !number(*t, "criteria", "weinstock_friction", k.weinstock_friction, 0.0, 1.0) ||
          !number(*t, "criteria", "duration_s", k.duration_s, 0.0025, 0.6))
        return false;
      if (!level.empty()) {
        const std::optional<monitor::AlertLevel> l = monitor::alert_level_from_string(level);
        if (l && *l != monitor::AlertLevel::normal)
          k.driver_level = *l;  // a driver alerts at caution at least
        else
          return fail("criteria.alert_level",
                      fmt::format("'{}' is not \"caution\", \"warning\" or \"critical\"", level));
      }
      if (const toml::node* v = t->get("drivers")) {
        std::string names;
        for (const monitor::Criterion x : monitor::kCriteria)
          names += fmt::format("{}{}", names.empty() ? "" : ", ", monitor::to_string(x));
        const toml::array* a = v->as_array();
        if (a == nullptr)
          return fail("criteria.drivers", fmt::format("must be an array of criterion names ({})", names));
        k.drivers = 0;
        for (const auto& e : *a) {
          const std::optional<monitor::Criterion> x =
              e.is_string() ? monitor::criterion_from_string(e.as_string()->get()) : std::nullopt;
          if (!x) {
            return fail("criteria.drivers",
                        fmt::format("{} is not a criterion ({})",
                                    e.is_string() ? fmt::format("'{}'", e.as_string()->get()) : "a non-string", names));
          }
          k.drivers = static_cast<std::uint8_t>(k.drivers | monitor::criterion_bit(*x));
        }
      }
      if (const std::string_view why = monitor::validate(k); !why.empty()) return fail("criteria", why);
    }
    return true;
  }

  bool read_prediction(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "prediction")) {
      if (!only(*t, "prediction", {"enabled", "map"}) || !boolean(*t, "prediction", "enabled", c.prediction) ||
          !string(*t, "prediction", "map", c.map))
        return false;
    }
    return true;
  }

  bool read_interfaces(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "interfaces")) {
      std::string security, naming;
      if (!only(*t, "interfaces", {"can", "dds", "dds_config", "dds_security", "dds_naming"}) ||
          !string(*t, "interfaces", "can", c.can_interface) || !boolean(*t, "interfaces", "dds", c.dds) ||
          !string(*t, "interfaces", "dds_config", c.dds_config) ||
          !string(*t, "interfaces", "dds_security", security) || !string(*t, "interfaces", "dds_naming", naming))
        return false;
      if (!naming.empty()) {
        const std::optional<dds::Naming> parsed = dds::parse_naming(naming);
        if (!parsed) return fail("interfaces.dds_naming", fmt::format("'{}' is not \"native\" or \"ros2\"", naming));
        c.dds_naming = *parsed;
      }
      if (!security.empty() && security != "required" && security != "optional")
        return fail("interfaces.dds_security", fmt::format("'{}' is not \"required\" or \"optional\"", security));
      if (!security.empty()) c.dds_security_required = security == "required";
    }
    return true;
  }

  bool read_realtime(const toml::table& root, MonitorConfig& c) {
    if (const toml::table* t = section(root, "realtime")) {
      if (!only(*t, "realtime", {"priority", "cpu", "lock_memory"}) ||
          !integer(*t, "realtime", "priority", c.realtime.priority, 0, 99) ||
          !integer(*t, "realtime", "cpu", c.realtime.cpu, -1, 1023) ||
          !boolean(*t, "realtime", "lock_memory", c.realtime.lock_memory))
        return false;
    }
    return true;
  }

  bool read_pair(const toml::table& root, MonitorConfig& c) {
    const toml::table* t = section(root, "pair");
    if (t == nullptr) return true;
    std::string level;
    int missing = static_cast<int>(c.pair.max_missing_periods);
    if (!only(*t, "pair", {"channel", "max_missing_ticks", "safe_level"}) ||
        !string(*t, "pair", "channel", c.pair_channel) ||
        !integer(*t, "pair", "max_missing_ticks", missing, 1, static_cast<int>(monitor::kMaxMissingPeriods)) ||
        !string(*t, "pair", "safe_level", level))
      return false;
    if (!c.pair_channel.empty() && c.pair_channel != "a" && c.pair_channel != "b")
      return fail("pair.channel", fmt::format("'{}' is not \"a\" (the master) or \"b\" (the checker)", c.pair_channel));
    c.pair.max_missing_periods = static_cast<std::uint32_t>(missing);
    if (!level.empty()) {
      const std::optional<monitor::AlertLevel> l = monitor::alert_level_from_string(level);
      if (!l || *l == monitor::AlertLevel::normal)
        return fail("pair.safe_level", fmt::format("'{}' is not caution, warning or critical", level));
      c.pair.safe_level = *l;
    }
    return true;
  }
};

MonitorConfigResult from_parse(const toml_reader::TomlParse& parsed, std::string_view source) {
  MonitorConfigResult r;
  if (!parsed.table) {
    r.error = parsed.error;
    return r;
  }
  Reader reader{source};
  if (!reader.read(*parsed.table, r.config)) {
    r.error = reader.error();
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace

MonitorConfigResult parse_monitor_config(std::string_view toml_text, std::string_view source_name) {
  return from_parse(toml_reader::parse_toml(toml_text, source_name), source_name);
}

MonitorConfigResult load_monitor_config(const std::string& path) {
  // Regular file, at most 1 MiB, nobody but its owner may change it or its directories (io/files).
  if (const files::FileCheck check = files::check_file(path, files::FileKind::configuration); !check.ok) {
    MonitorConfigResult r;
    r.error = check.error;
    return r;
  }
  return from_parse(toml_reader::parse_toml_file(path), path);
}

MonitorSettingsResult resolve_settings(const MonitorConfig& config) {
  MonitorSettingsResult r{};  // {}: VehicleParams has no member initializers
  const vehicle_data::VehicleChoiceResult v =
      vehicle_data::resolve_vehicle({config.vehicle, config.variants, config.creep, config.contact});
  if (!v.ok) {
    r.error = v.error;
    return r;
  }
  r.settings.vehicle = v.params;
  r.settings.contact_table = v.contact_table;
  r.settings.inputs = config.inputs;
  r.settings.track = config.track;
  r.settings.track_quality = monitor::make_quality_name(config.track_quality.c_str());
  r.settings.processing = config.processing;
  r.settings.alerts = config.alerts;
  r.settings.criteria = config.criteria;
  r.settings.prediction.caution_dq = config.alerts.caution_dq;
  r.settings.prediction.caution_unloading = config.alerts.unloading_caution;
  r.ok = true;
  return r;
}

}  // namespace derail::linux_port
