#include "derail/linux_port/realtime.hpp"

#include <fmt/format.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace derail::linux_port {

void apply_realtime(const RealtimeOptions& rt, std::FILE* err) {
  if (rt.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    fmt::print(err, "derail monitor: warning: mlockall failed ({}); running unlocked\n", std::strerror(errno));
  if (rt.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<unsigned>(rt.cpu), &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0)
      fmt::print(err, "derail monitor: warning: CPU affinity {} not set ({})\n", rt.cpu, std::strerror(errno));
  }
  if (rt.priority > 0) {
    sched_param sp{};
    sp.sched_priority = rt.priority;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      fmt::print(err, "derail monitor: warning: SCHED_FIFO {} not permitted ({}); normal scheduling\n", rt.priority,
                 std::strerror(errno));
  }
}

}  // namespace derail::linux_port
