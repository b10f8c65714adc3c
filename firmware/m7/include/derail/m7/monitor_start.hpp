#pragma once
// What the image does before its first tick, on every board: the settings (the built-in
// configuration, or a settings block a host wrote from a monitor configuration), then, with the
// prediction on, the curving map (the built-in vehicle's, in flash, or a map file's bytes), checked
// as the Linux port checks it (curving_map_identity.hpp: content hash, inputs hash of the
// vehicle, transition), then the monitor, in static storage. A settings block or a map the image
// cannot take is a start-up fault: the image sends one MonitorHealth frame with MH_Fault
// (start_up_fault_frame) instead of ticking, and says why. The monitor runs alone or, in the
// image that holds them (image_core.hpp), as one channel of a two-channel pair (docs/safety.md).
#include <cstddef>
#include <cstdint>

#include "derail/can/messages.hpp"
#include "derail/m7/text.hpp"
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/settings_block.hpp"

namespace derail::monitor {
class PairedCanMonitor;
}

namespace derail::m7 {

// What the loop body runs: the monitor alone on its bus, or channel a (master) or b (checker).
enum class ImageCore : std::uint8_t { alone, master, checker };

struct MonitorStart {
  monitor::LoopCore* core = nullptr;            // null on a fault
  monitor::PairedCanMonitor* paired = nullptr;  // the pair's channel; null alone
  monitor::MonitorFault fault = monitor::MonitorFault::none;
  Text<320> message;                  // the fault's reason, or what was started
  monitor::SettingsBlock block;       // the settings in force
  std::uint64_t settings_hash = 0;    // the block's content hash (0: the built-in settings)
  std::uint64_t map_inputs_hash = 0;  // the map's (0: prediction off)
};

// `settings` null: the built-in configuration. `map` null: the built-in vehicle's map. The names
// are for the messages. Constructs the one monitor of the image, as `core` says: call once. A
// paired channel takes the pair's default limits (CrossCheckConfig: the block carries no [pair]).
void start_monitor(const std::uint8_t* settings, std::size_t settings_size, const char* settings_name,
                   const std::uint8_t* map, std::size_t map_size, const char* map_name, MonitorStart& out,
                   ImageCore core = ImageCore::alone);

}  // namespace derail::m7
