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
