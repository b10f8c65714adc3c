#include "derail/linux_port/monitor_command.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <string>
#include <thread>

#include "derail/clocks/clocks.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/domain_config.hpp"
#include "derail/linux_port/cycle_histogram.hpp"
#include "derail/linux_port/dds_bridge.hpp"
#include "derail/linux_port/dds_port.hpp"
#include "derail/linux_port/monitor_setup.hpp"
#include "derail/linux_port/pair_core.hpp"
#include "derail/linux_port/process_clock.hpp"
#include "derail/linux_port/realtime.hpp"
#include "derail/linux_port/socketcan_port.hpp"
#include "derail/linux_port/tick_clock.hpp"
#include "derail/monitor/monitor_loop.hpp"

namespace derail::linux_port {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

constexpr std::uint32_t kDdsDomainId = 0;
constexpr std::int64_t kCheckerWait_ns = 5'000'000'000;

// The DDS domain (always an explicit configuration: loopback only unless --dds-config says else),
// its security as required, and the bridge on it for `paired` (null: a monitor alone), with its
// records when records_on_dds (a paired channel without CAN); false after saying why on err.
bool open_dds(const MonitorOptions& o, const MonitorConfig& config, const std::string& dds_config, dds::Domain& domain,
              DdsBridge& bridge, const monitor::PairedCanMonitor* paired, bool records_on_dds, std::FILE* err) {
  std::string why;
  const dds::DdsStatus st = dds_config.empty()
                                ? domain.open(kDdsDomainId, dds::loopback_domain_config_xml(kDdsDomainId))
                                : domain.open_from_file(kDdsDomainId, dds_config, why);
  if (st != dds::DdsStatus::ok) {
    fmt::print(err, "derail monitor: --dds{}: {} {}\n", dds_config.empty() ? "" : " --dds-config " + dds_config,
               dds::to_string(st), why.empty() ? domain.error() : why);
    return false;
  }
  // Security as Cyclone applied it (io/dds reads it back), never as the configuration claims.
  if (config.dds_security_required && !domain.security_enabled()) {
    fmt::print(err,
               "derail monitor: [interfaces] dds_security = \"required\" ({}), but the DDS domain of {} runs "
               "without DDS Security: refusing to start (give --dds-config FILE with a <Security> section)\n",
               o.config, dds_config.empty() ? "the built-in loopback configuration" : "--dds-config " + dds_config);
    return false;
  }
  // A checker sends no outputs, on CAN or DDS: the train hears the master only.
  const bool checker = paired != nullptr && paired->role() == monitor::PairRole::checker;
  if (const dds::DdsStatus b = bridge.open(domain, config.dds_naming, true, !checker); b != dds::DdsStatus::ok) {
    fmt::print(err, "derail monitor: --dds: {}\n", dds::to_string(b));
    return false;
  }
  if (paired == nullptr || !records_on_dds) return true;
  if (const dds::DdsStatus b = bridge.open_pair(paired->role()); b != dds::DdsStatus::ok) {
    fmt::print(err, "derail monitor: --dds, {}: the records' topics: {}\n", channel_words(paired->role()),
               dds::to_string(b));
    return false;
  }
  return true;
}

// The pair's part of the start line: ", channel a (master), records on DDS" (CAN when there is CAN:
// a checker never gets a record twice); "" for a monitor alone. A master with its records on DDS
// first waits, a bounded time, for the checker's reader: a record written before it matched
// would be lost (volatile), and the checker must hear the master's first tick.
std::string await_pair(const monitor::PairedCanMonitor* paired, bool records_on_dds, const DdsBridge& bridge) {
  if (paired == nullptr) return "";
  std::string words = ", " + channel_words(paired->role()) + (records_on_dds ? ", records on DDS" : ", records on CAN");
  if (!records_on_dds || paired->role() != monitor::PairRole::master) return words;
  const std::int64_t t0 = clocks::monotonic_ns();
  while (!bridge.record_reader_matched() && clocks::monotonic_ns() - t0 < kCheckerWait_ns)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return words +
         (bridge.record_reader_matched()
              ? fmt::format(" (the checker matched after {} ms)", (clocks::monotonic_ns() - t0) / 1'000'000)
              : fmt::format(" (no checker matched within {} s: running without)", kCheckerWait_ns / 1'000'000'000));
}

// "CAN vcan0 (inputs first) and DDS", "CAN vcan0" or "DDS (domain 0, loopback)".
std::string inputs_words(bool use_can, bool use_dds, const std::string& can_interface, const std::string& dds_config) {
  return use_can && use_dds ? "CAN " + can_interface + " (inputs first) and DDS"
         : use_can          ? "CAN " + can_interface
                            : std::string("DDS (domain 0") + (dds_config.empty() ? ", loopback)" : ")");
}

// What the run did, when it stops: ticks, cycle and wake-up times, frames, alerts.
void print_run_summary(std::FILE* out, const monitor::LoopCore& m, const monitor::MonitorLoop& loop,
                       const CycleHistogram& cycle, const CycleHistogram& wake, const SocketCanPort& can) {
  const monitor::MonitorCounters& c = m.counters();
  fmt::print(
      out,
      "derail monitor: stopped after {} ticks; overruns {}; cycle time p50 {} us, p99 {} us, p99.9 {} us, max {} us; "
      "wake-up latency p50 {} us, p99 {} us, p99.9 {} us, max {} us (not a real-time kernel: indicative)\n"
      "frames: {} in, {} rejected, {} out, {} not sent (queue full or link down); {} alerts; last level {}\n",
      c.ticks, loop.timing().overruns, cycle.percentile_us(0.5), cycle.percentile_us(0.99), cycle.percentile_us(0.999),
      cycle.max_ns() / 1000, wake.percentile_us(0.5), wake.percentile_us(0.99), wake.percentile_us(0.999),
      wake.max_ns() / 1000, c.inputs_received, c.inputs_rejected, c.frames_sent - can.dropped(), can.dropped(),
      c.alerts_sent, monitor::to_string(m.report().alert.level));
}

void print_dds_summary(std::FILE* out, const DdsBridge& bridge, const DdsPort& dds) {
  const DdsBridgeCounters d = bridge.counters();
  fmt::print(out,
             "dds: {} inputs taken ({} dropped, {} fed), {} input-lost events; "
             "published {} status, {} alerts, {} health ({} ticks dropped, {} write failures)\n",
             d.inputs_taken, d.inputs_dropped, dds.inputs_fed(), bridge.reader_counters().input_lost_events(),
             d.status_written, d.alerts_written, d.health_written, d.output_ticks_dropped, d.write_failures);
  if (!bridge.paired()) return;
  const dds::ReaderCounters peer = bridge.pair_reader_counters();
  fmt::print(out,
             "dds records: {} written ({} write failures), {} read ({} fed), {} dropped; the other channel's "
             "writer: {} deadlines missed, {} lost, {} matched at the stop\n",
             d.records_written, d.record_write_failures, d.records_read, dds.records_fed(), d.records_dropped,
             peer.deadline_missed, peer.writers_lost, peer.writers_matched);
}

}  // namespace

int run_monitor_command(const MonitorOptions& o, std::FILE* out, std::FILE* err) {
  // --seconds: absent (0) or finite, at least one tick and at most a year; anything else (a
  // negative, NaN, infinite or sub-tick value) would have run for ever.
  if (o.seconds != 0.0 && !(o.seconds >= 0.005 && o.seconds <= 366.0 * 86400.0)) {
    fmt::print(err, "derail monitor: --seconds {}: must be finite, 0.005 ... 31622400 s (a year), or absent\n",
               o.seconds);
    return 2;
  }
  if (!o.channel.empty() && o.channel != "a" && o.channel != "b") {
    fmt::print(err, "derail monitor: --channel {}: must be a (the master) or b (the checker)\n", o.channel);
    return 2;
  }
  MonitorSetupResult s = set_up_monitor(o.config, o.map);
  if (!s.ok) {
    fmt::print(err, "derail monitor: {}\n", s.error);
    return 2;
  }
  const std::int64_t setup_done_ns = clocks::monotonic_ns();
  MonitorSetup& setup = s.setup;
  MonitorConfig& config = setup.config;
  if (!o.can_interface.empty()) config.can_interface = o.can_interface;
  if (!o.channel.empty()) config.pair_channel = o.channel;
  if (const std::optional<dds::Naming> naming = dds::parse_naming(o.dds_naming)) config.dds_naming = *naming;
  PairCore pair(config.pair_channel, setup.settings, setup.map.get(), config.pair);
  const bool use_dds = o.dds || config.dds;
  const bool use_can = !config.can_interface.empty();
  const std::string dds_config = !o.dds_config.empty() ? o.dds_config : config.dds_config;
  if (!use_can && !use_dds) {
    fmt::print(err, "derail monitor: no input: give --can IFACE and/or --dds (or interfaces in the configuration)\n");
    return 2;
  }
  SocketCanPort can;
  if (use_can) {
    // A paired channel's socket queue holds about 4 s of a 10 000 frames/s storm.
    constexpr int kPairedReceiveBuffer_bytes = 32 << 20;
    if (const std::string e = can.open(config.can_interface, pair.receive_ids(),
                                       pair.paired() != nullptr ? kPairedReceiveBuffer_bytes : 0);
        !e.empty()) {
      fmt::print(err, "derail monitor: --can {}: {}\n", config.can_interface, e);
      return 2;
    }
  }
  dds::Domain domain;
  auto bridge = std::make_unique<DdsBridge>();
  // Records on DDS only without CAN: on CAN they are among the frames already.
  const bool records_on_dds = pair.paired() != nullptr && use_dds && !use_can;
  if (use_dds && !open_dds(o, config, dds_config, domain, *bridge, pair.paired(), records_on_dds, err)) return 2;
  const std::string pair_line = await_pair(pair.paired(), records_on_dds, *bridge);
  auto cycle = std::make_unique<CycleHistogram>();  // 80 kB each: not on the stack
  auto wake = std::make_unique<CycleHistogram>();
  DdsPort dds(*bridge, *cycle);
  const std::string where = inputs_words(use_can, use_dds, config.can_interface, dds_config) +
                            (use_dds && config.dds_naming == dds::Naming::ros2 ? ", ROS 2 names" : "");
  const char* dds_security = !use_dds ? "" : domain.security_enabled() ? ", DDS security on" : ", DDS security off";
  MonotonicTickClock clock(g_stop, o.seconds > 0.0 ? std::llround(o.seconds * 1e9) : 0);
  monitor::MonitorLoop loop(
      pair.core(), clock,
      monitor::MonitorLoopPorts{
          use_can ? &can : nullptr, use_dds ? &dds : nullptr, {use_can ? &can : nullptr, use_dds ? &dds : nullptr}});
  const std::int64_t ready_ns = clocks::monotonic_ns();
  fmt::print(out,
             "derail monitor: on {}{}{}, vehicle {}, prediction {} (map {}), start-up {:.1f} ms to the first tick "
             "(configuration and map {:.1f} ms); SIGINT/SIGTERM stops\n",
             where, dds_security, pair_line, config.vehicle, setup.map ? "on" : "off",
             setup.map ? setup.map_source : std::string("none"),
             static_cast<double>(ready_ns - process_start_ns()) * 1e-6,
             static_cast<double>(setup_done_ns - process_start_ns()) * 1e-6);
  (void)std::fflush(out);  // a status line: the run goes on if it cannot be flushed
  apply_realtime(config.realtime, err);
  if (std::signal(SIGINT, on_stop_signal) == SIG_ERR || std::signal(SIGTERM, on_stop_signal) == SIG_ERR) {
    fmt::print(err, "derail monitor: the SIGINT/SIGTERM handler could not be installed\n");
  }
  if (use_dds) bridge->start();

  while (loop.step()) {
    wake->add_ns(loop.timing().wake_latency_ns);
    cycle->add_ns(loop.last_cycle_ns());
  }
  if (use_dds) bridge->stop();
  print_run_summary(out, pair.core(), loop, *cycle, *wake, can);
  if (pair.paired() != nullptr) {
    fmt::print(out, "{}", pair_summary(*pair.paired()));
    // A frame the socket's queue dropped is an input only the other channel consumed.
    if (use_can) fmt::print(out, "pair: {} frames lost in the socket queue\n", can.socket().stats().rx_queue_drops);
  }
  if (use_dds) print_dds_summary(out, *bridge, dds);
  return 0;
}

}  // namespace derail::linux_port
