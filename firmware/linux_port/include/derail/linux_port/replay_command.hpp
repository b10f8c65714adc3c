#pragma once
// `derail replay INPUT.log [--out OUTPUT.log] [--config FILE]`: the monitor's loop in virtual time.
// Ticks every period (Monitor::kTick_ns) from the first frame's timestamp; each tick consumes the
// frames stamped at or before it; every output frame is written with the tick's virtual timestamp.
// Same input, same output, byte for byte. Prints a timeline of Y/Q, levels and alerts.
// Streams: the log is scanned once (its span, its first bad line) and read again as it is replayed
// (log_port::StreamedLogSource, the Cortex-M7 image's source); the output goes to a temporary
// beside --out as it is produced, renamed at the end; the timeline is printed as it goes. Memory
// does not depend on the log's length or span.
#include <cstdint>
#include <cstdio>
#include <string>

#include "derail/can/can_frame.hpp"
#include "derail/candump/frame_stream.hpp"

namespace derail::linux_port {

struct ReplayOptions {
  std::string input;
  std::string output;                 // "" none
  std::string config;                 // "" defaults
  std::string map;                    // "" the configuration's (or the built-in) curving map
  double timeline_every_s = 1.0;      // a timeline line at least this often (and on every level change)
  std::string channel;                // "a" or "b": one channel of a pair (overrides [pair] channel)
  bool quiet = false;                 // no timeline
  bool skip_non_frame_lines = false;  // skip (and count) log lines that are not frames instead of failing
  bool accept_clock_steps = false;    // a timestamp earlier than the previous one is a clock step, not an error
  double max_gap_s = static_cast<double>(candump::kDefaultMaxGap_ns) * 1e-9;  // longer gaps are shortened to it
};

// What a caller sees of a replay as it runs (the command line's --plot draws from it): every input
// frame the monitor took and every output frame, each with its time, in order. Nothing is kept.
class ReplayObserver {
 public:
  // Before the first tick: the first frame's time and the last one's.
  virtual void begin(std::int64_t first_ns, std::int64_t last_ns) = 0;
  virtual void input(const can::CanFrame& frame, std::int64_t time_ns) = 0;
  virtual void output(const can::CanFrame& frame, std::int64_t time_ns) = 0;

 protected:
  ~ReplayObserver() = default;
};

// The options' own errors ("--timeline-every-s must be finite and > 0"), or "".
std::string validate(const ReplayOptions& o);

// Exit status: 0; 2 for a configuration, map, input log or option it cannot take (the message on
// `err` names the file and the line); 1 when an output could not be written (the timeline on
// `out` included).
int run_monitor_replay_command(const ReplayOptions& o, std::FILE* out, std::FILE* err,
                               ReplayObserver* observer = nullptr);

}  // namespace derail::linux_port
