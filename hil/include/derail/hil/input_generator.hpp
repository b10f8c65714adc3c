#pragma once
// Scenario -> the train's input frames (candump LoggedFrames: VehicleMotion, TrackGeometry,
// TrackPreview, E2E-correct except where a fault says otherwise, plus fault frames: corrupted
// copies, unknown ids, SocketCAN error frames) and the bus actions (interface down/up) that are
// not frames. Deterministic: the same scenario gives the same frames, bit for bit (jitter from
// std::mt19937_64 used raw, no std:: distribution).
//
// Time: frame k of a message with rate f is sent at kGeneratedStart_ns + offset + k/f (+ jitter),
// offsets 0 / 1 / 2 ms for VehicleMotion / TrackGeometry / TrackPreview so they do not collide;
// the first VehicleMotion frame (never jittered) is scenario time 0. The vehicle's distance is
// the integral of the speed profile on a 1 ms grid.
#include <cstdint>
#include <string>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/hil/bus_action.hpp"
#include "derail/hil/scenario.hpp"

namespace derail::hil {

// An arbitrary wall-clock start (2023-11-14), as in the existing golden recordings.
inline constexpr std::int64_t kGeneratedStart_ns = 1'700'000'000'000'000'000;

// Memory: a scenario is generated whole, in memory, not streamed, because every caller needs all
// of its frames at once (`derail-hil run` replays them and evaluates the expectations against
// them; the log is written sorted by time after the storms are merged in). So it is bounded by
// a stated limit instead: at most kMaxGeneratedFrames frames (periodic frames, storm frames,
// error frames), about 100 bytes each in memory, twice that while sorting: ~0.2 GB at most.
// That is an hour of the default rates (130 frames/s: 468 000 frames), or 333 s at the highest
// (3 x 1000 Hz). Besides the frames the generator keeps O(1) per message (the kinematics are
// integrated as the frames are made, not stored on their 1 ms grid). The scenario reader
// (scenario_toml.cpp) refuses a scenario over the limit, naming the key; generate_inputs()
// refuses it too, for scenarios built in code.
inline constexpr std::uint64_t kMaxGeneratedFrames = 1'000'000;

// An upper bound of the frames generate_inputs() makes for the scenario (exact but for drops
// and silences, which it counts as sent); saturates instead of overflowing.
std::uint64_t generated_frame_bound(const Scenario& scenario);
// The periodic input frames alone (no storms, no error frames).
std::uint64_t periodic_frame_bound(const Scenario& scenario);
// The storm frames of one fault (crc with rate_hz, unknown_ids), 0 for the other kinds.
std::uint64_t storm_frame_bound(const Scenario& scenario, const Fault& fault);

struct GeneratedInputs {
  std::vector<candump::LoggedFrame> frames;  // sorted by time
  std::vector<BusAction> actions;            // sorted by time
};

struct GenerateResult {
  bool ok = false;
  std::string error;
  GeneratedInputs inputs;
};

GenerateResult generate_inputs(const Scenario& scenario);

// Offline stand-in for the bus actions: the frames with the interface down (from an iface_down
// until the next iface_up) removed.
std::vector<candump::LoggedFrame> without_interface_down(const std::vector<candump::LoggedFrame>& frames,
                                                         const std::vector<BusAction>& actions);

// The bus actions of a scenario relative to an input log whose first frame is scenario time 0.
std::vector<BusAction> bus_actions(const Scenario& scenario, std::int64_t origin_ns);

}  // namespace derail::hil
