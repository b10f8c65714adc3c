#include "derail/linux_port/process_clock.hpp"

#include "derail/clocks/clocks.hpp"

namespace derail::linux_port {

namespace {
struct StartStamp {
  std::int64_t ns = clocks::monotonic_ns();
};
// Priority 101: the earliest a program may ask for.
const StartStamp g_process_start __attribute__((init_priority(101)));
}  // namespace

std::int64_t process_start_ns() { return g_process_start.ns; }

}  // namespace derail::linux_port
