#pragma once
// Reads a scenario TOML file (format: hil/README.md) into a Scenario. Every error names the file,
// the key and the reason: "hil/scenarios/x.toml: key 'route[1].radius_m': must be >= 0". Unknown
// keys are errors too (a typo must not silently drop an expectation). Never throws.
#include <string>
#include <string_view>

#include "derail/hil/scenario.hpp"

namespace derail::hil {

struct ScenarioResult {
  bool ok = false;
  Scenario scenario;
  std::string error;
};

// monitor_config is resolved relative to the scenario file's directory.
ScenarioResult load_scenario(const std::string& path);
// `source_name` stands for the file in errors and is the base of relative paths.
ScenarioResult parse_scenario(std::string_view toml_text, const std::string& source_name);

}  // namespace derail::hil
