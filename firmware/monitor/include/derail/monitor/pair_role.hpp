#pragma once
// Which channel of a two-channel pair a monitor is (docs/safety.md): the master (channel A) ticks on
// its own clock and leads, the checker (channel B) follows its records. Each role sends its records
// on its own CAN ids and DDS topic, so no two nodes ever send one id. Freestanding, header only.
#include <cstdint>

namespace derail::monitor {

enum class PairRole : std::uint8_t { master, checker };

// The channel whose records a channel of `role` receives.
constexpr PairRole other_role(PairRole role) { return role == PairRole::master ? PairRole::checker : PairRole::master; }

}  // namespace derail::monitor
