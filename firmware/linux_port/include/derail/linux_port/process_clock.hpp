#pragma once
// When this process started, as CLOCK_MONOTONIC nanoseconds: taken by the first static
// initialiser of the program (before main and before the libraries' own), so a start-up time
// measured from it covers loading the configuration, the map and everything else up to the first
// tick (not the dynamic loader's work before it: about a millisecond).
#include <cstdint>

namespace derail::linux_port {

std::int64_t process_start_ns();

}  // namespace derail::linux_port
