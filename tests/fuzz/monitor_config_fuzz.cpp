// libFuzzer target: the monitor's configuration TOML, as `derail monitor`, `derail replay --config`
// and `derail config export` read it: linux_port::load_monitor_config on a file holding the fuzzed
// bytes (the file checks, io/toml_reader's parser and every key reader), then resolve_settings (the
// vehicle, its variants, creep law and contact model), then the settings block that
// `derail config export` writes from the settings.
//
// Checked, besides no crash, no leak and no UB (ASan/UBSan):
//  - load_monitor_config (the file) and parse_monitor_config (the text) agree, error included;
//  - a refused file has an error that starts with the file's name and says where: a TOML syntax
//    error with its line:col, or the key ("key 'alerts.warning_dq'") or section it is about;
//  - an accepted configuration's values lie in the documented ranges (validate() of the alert
//    thresholds, the criteria and the processing is clean; every number finite);
//  - its settings (when the vehicle resolves) go into a settings block that reads back ok and
//    re-serialises to the same bytes, as `derail config export` needs.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "derail/linux_port/monitor_config.hpp"
#include "derail/monitor/alert_logic.hpp"
#include "derail/monitor/criteria.hpp"
#include "derail/monitor/dq_processor.hpp"
#include "derail/monitor/settings_block.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

void check_error(const std::string& e, const std::string& path) {
  FUZZ_CHECK_MSG(!e.empty(), "refused without an error");
  FUZZ_CHECK_MSG(e.rfind(path, 0) == 0, "the error does not start with the file: %s", e.c_str());
  const bool syntax = e.find("TOML syntax error") != std::string::npos;
  const bool key = e.find("key '") != std::string::npos || e.find("section '") != std::string::npos ||
                   e.find("table '") != std::string::npos;
  FUZZ_CHECK_MSG(syntax || key, "the error names neither a line nor a key: %s", e.c_str());
  if (syntax) {
    // "FILE:LINE:COL: TOML syntax error"
    const std::string_view rest = std::string_view(e).substr(path.size());
    FUZZ_CHECK_MSG(rest.size() > 1 && rest[0] == ':' && rest[1] >= '1' && rest[1] <= '9', "no line: %s", e.c_str());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = derail::fuzz::temp_path("monitor.toml");
  derail::fuzz::write_file(path, text);

  const linux_port::MonitorConfigResult r = linux_port::load_monitor_config(path);
  const linux_port::MonitorConfigResult t = linux_port::parse_monitor_config(text, path);
  FUZZ_CHECK_MSG(r.ok == t.ok && r.error == t.error, "file: %s / text: %s", r.error.c_str(), t.error.c_str());
  if (!r.ok) {
    check_error(r.error, path);
    return 0;
  }
  FUZZ_CHECK(r.error.empty());
  const linux_port::MonitorConfig& c = r.config;
  FUZZ_CHECK(in(c.inputs.speed_stale_s, 0.005, 10.0));
  FUZZ_CHECK(in(c.inputs.geometry_stale_s, 0.005, 60.0));
  FUZZ_CHECK(in(c.inputs.untrusted_after_s, 0.005, 600.0));
  FUZZ_CHECK(in(c.track.transition_m, 0.0, 2000.0));
  FUZZ_CHECK(monitor::validate(c.alerts).empty());
  FUZZ_CHECK(monitor::validate(c.criteria).empty());
  FUZZ_CHECK(monitor::DqProcessor::validate(c.processing).empty());
  FUZZ_CHECK(c.realtime.priority >= 0 && c.realtime.priority <= 99);
  FUZZ_CHECK(c.realtime.cpu >= -1 && c.realtime.cpu <= 1023);
  FUZZ_CHECK(c.contact.empty() || c.contact == "profile" || c.contact == "conical");

  // The vehicle: only the built-in names (a fuzzed path would read files the harness does not own).
  if (c.vehicle != "default" && c.vehicle != "manchester") return 0;
  const linux_port::MonitorSettingsResult s = linux_port::resolve_settings(c);
  if (!s.ok) {
    FUZZ_CHECK_MSG(!s.error.empty(), "settings refused without an error");
    return 0;
  }
  monitor::SettingsBlock block;
  block.settings = s.settings;
  block.prediction = c.prediction;
  std::vector<std::uint8_t> bytes(monitor::settings_block_size());
  FUZZ_CHECK(monitor::serialise_settings_block(block, bytes.data(), bytes.size()) == bytes.size());
  monitor::SettingsBlock back;
  const monitor::SettingsParse p = monitor::parse_settings_block(bytes.data(), bytes.size(), back);
  FUZZ_CHECK_MSG(p.ok(), "an accepted configuration's settings block does not read back: %s %s",
                 monitor::to_string(p.status), p.invalid);
  std::vector<std::uint8_t> again(bytes.size());
  FUZZ_CHECK(monitor::serialise_settings_block(back, again.data(), again.size()) == again.size());
  FUZZ_CHECK(again == bytes);
  return 0;
}
