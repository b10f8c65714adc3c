#include "derail/can/controller_state.hpp"

#include "derail/can/error_frame.hpp"

namespace derail::can {

using namespace error_frame;

const char* to_string(ControllerState s) noexcept {
  switch (s) {
    case ControllerState::active: return "active";
    case ControllerState::warning: return "warning";
    case ControllerState::passive: return "passive";
    case ControllerState::bus_off: return "bus_off";
  }
  return "?";
}

bool ControllerMonitor::on_error_frame(std::uint32_t error_class, const std::array<std::uint8_t, 8>& data,
                                       std::uint8_t dlc) noexcept {
  ++counters_.error_frames;
  const std::uint32_t cls = error_class;
  const std::uint8_t crtl = dlc > 1 ? data[1] : 0;
  if ((cls & kClassController) != 0U && (crtl & (kCtrlRxOverflow | kCtrlTxOverflow)) != 0U) {
    ++counters_.controller_overflows;
  }
  // Error counters in data[6..7]: flagged by kClassCounters; older drivers fill them in
  // kClassController frames without the flag.
  if (dlc == 8 && (cls & (kClassCounters | kClassController)) != 0U) {
    counters_.tx_error_counter = data[6];
    counters_.rx_error_counter = data[7];
  }

  bool known = false;
  ControllerState next = state_;
  if ((cls & kClassBusOff) != 0U) {
    next = ControllerState::bus_off;
    known = true;
  } else if ((cls & kClassController) != 0U && (crtl & (kCtrlRxPassive | kCtrlTxPassive)) != 0U) {
    next = ControllerState::passive;
    known = true;
  } else if ((cls & kClassController) != 0U && (crtl & (kCtrlRxWarning | kCtrlTxWarning)) != 0U) {
    next = ControllerState::warning;
    known = true;
  } else if (((cls & kClassController) != 0U && (crtl & kCtrlActive) != 0U) || (cls & kClassRestarted) != 0U) {
    next = ControllerState::active;
    known = true;
  }
  if ((cls & kClassRestarted) != 0U) ++counters_.restarts;
  if (!known || next == state_) return false;
  switch (next) {
    case ControllerState::warning: ++counters_.warning_events; break;
    case ControllerState::passive: ++counters_.passive_events; break;
    case ControllerState::bus_off: ++counters_.bus_off_events; break;
    case ControllerState::active: break;
  }
  state_ = next;
  return true;
}

}  // namespace derail::can
