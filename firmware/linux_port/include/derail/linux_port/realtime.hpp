#pragma once
// The live loop's real-time options: mlockall, CPU affinity, SCHED_FIFO. Each degrades to a
// warning where it is not permitted (no CAP_SYS_NICE, no CAP_IPC_LOCK, ulimit -r 0).
#include <cstdio>

#include "derail/linux_port/monitor_config.hpp"

namespace derail::linux_port {

void apply_realtime(const RealtimeOptions& rt, std::FILE* err);

}  // namespace derail::linux_port
