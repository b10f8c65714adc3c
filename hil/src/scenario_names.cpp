#include "derail/hil/scenario.hpp"

#include <array>

namespace derail::hil {

std::string_view to_string(FaultKind kind) {
  // Indexed by the kind's value: the names scenario files spell.
  constexpr std::array<std::string_view, 12> kNames{
      "drop",        "crc",     "freeze_counter", "jump_counter", "stale",      "out_of_range",
      "unknown_ids", "bus_off", "error_passive",  "restart",      "iface_down", "iface_up",
  };
  static_assert(kNames.size() == static_cast<std::size_t>(FaultKind::iface_up) + 1, "a name for every FaultKind");
  const auto i = static_cast<std::size_t>(kind);
  return i < kNames.size() ? kNames[i] : "?";
}

}  // namespace derail::hil
