#pragma once
// `derail-hil replay`: replays any candump log onto a CAN interface with its logged timing
// (like canplayer, any interface name and timestamps in the log), optionally records the bus
// meanwhile and writes what it saw as a candump log in the input's time base, and prints the
// timing error (send - scheduled) summary.
//
//   derail-hil replay INPUT.log [--iface vcan0] [--record OUT.log] [--record-all]
//                     [--record-extra-s 1.0] [--loop N] [--lead-s 0.2]
#include <cstddef>
#include <cstdio>
#include <string>

namespace derail::hil {

struct ReplayCommandOptions {
  std::string iface = "vcan0";
  std::string input_log;
  std::string record_log;       // empty: no recording
  bool record_all = false;      // every frame (inputs, error frames too), else 0x200..0x2FF
  double record_extra_s = 1.0;  // recording goes on this long after the last frame
  std::size_t loops = 1;        // the log replayed N times back to back
  double lead_s = 0.2;          // from opening the bus to the first frame
};

// 0: replayed (and recorded); 1: bus or recording failed, or frames could not be sent; 2: the
// input log is unreadable or malformed (each error names the file and line).
int run_replay_command(const ReplayCommandOptions& options, std::FILE* out, std::FILE* err);

}  // namespace derail::hil
