#pragma once
// `derail-hil replay`: replays any candump log onto a CAN interface with its logged timing
// (like canplayer, any interface name and timestamps in the log), optionally records the bus
// meanwhile and writes what it saw as a candump log in the input's time base, and prints the
// timing error (send - scheduled) summary.
//
//   derail-hil replay INPUT.log [--iface vcan0] [--record OUT.log] [--record-all]
//                     [--record-extra-s 1.0] [--loop N] [--lead-s 0.2]
//
// Streamed, in memory independent of the log's length: a first pass checks the log (each error
// names the file and line, exit 2: a malformed line, a timestamp earlier than the one before it,
// `time_goes_backwards`; gaps over an hour are shortened to it and reported, the readers' clock
// rule, candump/frame_stream.hpp), then the log is read again in blocks of 4096 frames as it is
// replayed (each --loop rereads it). The recording is written as it comes to a temporary beside
// OUT.log, renamed at the end (RecordWriter): a failed run leaves no partial file; OUT.log may not
// be a link, a directory or the input (exit 2), a device or a FIFO is written through.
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

// 0: replayed (and recorded); 1: bus or recording failed (a write included), or frames could not
// be sent; 2: the input log is unreadable or malformed (each error names the file and line), or
// --record names a target that is refused.
int run_bus_replay_command(const ReplayCommandOptions& options, std::FILE* out, std::FILE* err);

// How long run_bus_replay_command takes, in s, from a scan of the input (its span after the clock
// rule, every loop, the lead and the recording's extra time): for a guest's timeout. 0 when the
// log cannot be scanned (the run then reports why).
double replay_duration_s(const ReplayCommandOptions& options);

}  // namespace derail::hil
