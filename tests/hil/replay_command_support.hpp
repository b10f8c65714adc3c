#pragma once
// `derail-hil replay` (run_bus_replay_command) run with its standard streams in temporary files: the
// status and what it wrote to standard error.
#include <cstdio>
#include <string>

#include "derail/hil/replay_command.hpp"

namespace derail::hil {

inline std::string run_and_capture_err(const ReplayCommandOptions& o, int& status) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  status = run_bus_replay_command(o, out, err);
  std::rewind(err);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, err) != nullptr) text += buf;
  std::fclose(out);
  std::fclose(err);
  return text;
}

}  // namespace derail::hil
