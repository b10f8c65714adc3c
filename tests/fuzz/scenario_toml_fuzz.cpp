// libFuzzer target: HIL scenario TOML (hil/src/scenario_toml.cpp, `derail-hil run FILE.toml`):
// hil::load_scenario on a file holding the fuzzed bytes (named fuzz.toml: a scenario's name must be
// its file's), and parse_scenario on the same text.
//
// Checked, besides no crash, no leak and no UB (ASan/UBSan):
//  - the file and the text give the same result;
//  - a refused scenario has an error that starts with the file's name and names a line:col (TOML
//    syntax) or a key ("key 'route[1].radius_m'");
//  - an accepted scenario has the file's name, a finite duration in range, at least one route
//    segment with finite, non-negative lengths and transitions that fit, at least one speed
//    point (finite), an interface of 1..15 characters;
//  - its [monitor] overrides, printed back by toml++, read again as TOML (the HIL writes them
//    into the monitor's configuration file).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "derail/hil/scenario_toml.hpp"
#include "derail/toml_reader/toml_reader.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

void check_error(const std::string& e, const std::string& path) {
  FUZZ_CHECK_MSG(!e.empty(), "refused without an error");
  FUZZ_CHECK_MSG(e.rfind(path, 0) == 0, "the error does not start with the file: %s", e.c_str());
  const bool syntax = e.find("TOML syntax error") != std::string::npos;
  const bool key = e.find("key '") != std::string::npos;
  FUZZ_CHECK_MSG(syntax || key, "the error names neither a line nor a key: %s", e.c_str());
  if (syntax) {
    const std::string_view rest = std::string_view(e).substr(path.size());
    FUZZ_CHECK_MSG(rest.size() > 1 && rest[0] == ':' && rest[1] >= '1' && rest[1] <= '9', "no line: %s", e.c_str());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = derail::fuzz::temp_path("fuzz.toml");
  derail::fuzz::write_file(path, text);
  const hil::ScenarioResult f = hil::load_scenario(path);
  const hil::ScenarioResult t = hil::parse_scenario(text, path);
  FUZZ_CHECK_MSG(f.ok == t.ok && f.error == t.error, "file: %s / text: %s", f.error.c_str(), t.error.c_str());
  if (!f.ok) {
    check_error(f.error, path);
    return 0;
  }
  const hil::Scenario& s = f.scenario;
  FUZZ_CHECK(s.name == "fuzz");
  FUZZ_CHECK_MSG(std::isfinite(s.duration_s) && s.duration_s >= 0.1, "duration %g", s.duration_s);
  FUZZ_CHECK(!s.route.empty());
  for (const hil::RouteSegment& r : s.route) {
    FUZZ_CHECK(std::isfinite(r.length_m) && r.length_m > 0.0);
    FUZZ_CHECK(std::isfinite(r.radius_m) && (r.radius_m == 0.0 || r.radius_m >= 100.0));
    FUZZ_CHECK(std::isfinite(r.cant_mm) && std::isfinite(r.entry_transition_m) && std::isfinite(r.exit_transition_m));
    FUZZ_CHECK(r.entry_transition_m >= 0.0 && r.exit_transition_m >= 0.0);
    FUZZ_CHECK(r.entry_transition_m + r.exit_transition_m <= r.length_m);
  }
  FUZZ_CHECK(!s.speed.points.empty());
  for (const hil::SpeedPoint& p : s.speed.points) FUZZ_CHECK(std::isfinite(p.at) && std::isfinite(p.speed_kmh));
  FUZZ_CHECK(!s.interface_name.empty() && s.interface_name.size() <= 15);
  if (!s.monitor_inline.empty()) {
    const toml_reader::TomlParse again = toml_reader::parse_toml(s.monitor_inline, "monitor overrides");
    FUZZ_CHECK_MSG(again.table.has_value(), "the [monitor] overrides as printed do not read back: %s\n%s",
                   again.error.c_str(), derail::fuzz::printable(s.monitor_inline).c_str());
  }
  return 0;
}
