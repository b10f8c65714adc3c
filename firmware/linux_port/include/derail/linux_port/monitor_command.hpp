#pragma once
// `derail monitor`: the live 200 Hz loop on the clock (CLOCK_MONOTONIC, absolute deadlines),
// SocketCAN in and out, real-time options, a clean stop with a summary on SIGINT/SIGTERM.
#include <cstdio>
#include <string>

namespace derail::linux_port {

struct MonitorOptions {
  std::string can_interface;  // overrides the configuration's
  std::string config;
  std::string map;  // overrides the configuration's curving map
  bool dds = false;
  std::string dds_config;
  std::string dds_naming;  // "native" or "ros2" (overrides [interfaces] dds_naming); "" the configuration's
  double seconds = 0.0;    // > 0: stop by itself after this long (tests, HIL)
  std::string channel;     // "a" or "b": one channel of a pair (overrides [pair] channel); "" the configuration's
};

int run_monitor_command(const MonitorOptions& o, std::FILE* out, std::FILE* err);

}  // namespace derail::linux_port
