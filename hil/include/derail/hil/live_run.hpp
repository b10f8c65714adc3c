#pragma once
// One live HIL run against the real monitor on a CAN bus:
//  1. starts `derail monitor --can IFACE [--dds] [--config CFG] --seconds LIMIT` as a child, its
//     stdout and stderr kept as monitor_log, and waits for its ready line
//     ("derail monitor: on ");
//  2. starts a BusRecorder (the monitor's outputs, 0x200..0x2FF, with kernel receive times),
//     written as they come to record_log (RecordWriter: a temporary renamed at the end, memory
//     one block) and read back for `output` (at most kMaxWholeOutputFrames, whole_log.hpp), or
//     without record_log kept in memory;
//  3. replays the input with its logged timing (BusReplayer) - over CAN, or with dds_inputs as
//     DDS TrackInput samples (DdsInputFeeder; error frames stay on CAN), bus actions at their
//     times;
//  4. waits tail_s, SIGINTs the monitor, collects its exit status and summary, stops the
//     recorder.
// The output frames come back in the input log's time base. The child never outlives the call
// (killed on every error path, and PR_SET_PDEATHSIG if this process dies). DDS stays on the
// loopback-only domain configuration of io/dds. Not for the 200 Hz path: it allocates, spawns,
// blocks.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/hil/bus_action.hpp"
#include "derail/hil/replay_timing.hpp"

namespace derail::hil {

struct LiveRunOptions {
  std::string iface = "vcan0";
  std::string derail_exe;
  std::string monitor_config;  // may be empty
  bool dds_inputs = false;
  // dds_inputs: the feeder's own Cyclone XML (e.g. `derail-dds-config --identity publisher`, the
  // authorised input publisher of a secured domain); "" = the loopback-only default. The
  // monitor's side is its configuration's [interfaces] dds_config.
  std::string dds_config;
  // dds_inputs: "ros2" the feeder and the monitor (--dds-naming) under ROS 2 names; "" or "native" the native ones.
  std::string dds_naming;
  double tail_s = 1.0;
  // Added beyond the contract (defaults keep it):
  double monitor_seconds = 0;       // --seconds for the monitor; 0 = log length + tail + 30 s (a backstop)
  double ready_timeout_s = 120;     // for the ready line (prediction's start-up: 5-10 s, more in UML)
  double lead_s = 0.2;              // from the recorder's start to the first frame
  double stop_timeout_s = 15;       // after SIGINT, before SIGKILL
  double dds_match_timeout_s = 15;  // for the monitor's DDS reader to match our writer
  double dds_settle_s = 0.5;        // then for the reader to match us too (volatile: samples
                                    // written before that are lost to it)
  bool record_all_frames = false;   // record inputs and error frames too, not only 0x200..0x2FF
  std::string record_log;           // the recording, written as it comes; "" = kept in memory
  // A two-channel pair: this derail runs as the checker (`--channel b`), started first, and the
  // monitor as the master (`--channel a`); both must print their ready lines; the master is stopped
  // first. "" = the monitor alone.
  std::string pair_checker_exe;
};

struct LiveRunResult {
  bool ok = false;
  std::string error;
  std::vector<candump::LoggedFrame> output;  // input log's time base
  ReplayTiming timing;
  std::string monitor_log;
  int monitor_exit_status = -1;  // exit code, or 128 + signal
  // Added beyond the contract: the monitor's summary (monitor_log from "derail monitor:
  // stopped after"; empty if it printed none) and the replay's details.
  std::string monitor_summary;
  std::uint64_t recorder_queue_drops = 0;       // output frames lost in the recorder's socket queue
  std::uint64_t dds_rejected_input_frames = 0;  // dds_inputs: input frames with no DDS form (dropped)
  // A pair: the checker's output and exit status, and when the first channel was told to stop
  // (input's time base: the records after it are not the pair's to judge).
  std::string checker_log;
  int checker_exit_status = -1;
  std::int64_t stop_ns = INT64_MAX;
};

LiveRunResult run_live(const std::vector<candump::LoggedFrame>& input, std::span<const BusAction> actions,
                       const LiveRunOptions& options);

}  // namespace derail::hil
