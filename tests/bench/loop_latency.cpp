// Wake-up latency of the monitor's loop, cyclictest style. The loop has the shape of
// `derail monitor`: absolute 5 ms deadlines on CLOCK_MONOTONIC (clock_nanosleep TIMER_ABSTIME),
// missed periods counted and skipped. Each wake-up's latency (actual wake - deadline) goes into a
// histogram; printed as log buckets with p50/p99/p99.9/max and the overruns.
//
//   loop_latency [--seconds 10] [--tick] [--load] [--cpu 0] [--priority 80] [--mlock] [--csv FILE]
//
// --tick does a real monitor tick each period (default vehicle, standard curving map, inputs at
// their bus rates on a curve), and reports its cycle time too. --load busy-loops a thread pinned to
// another core for the run (the loop itself is pinned to --cpu). --priority asks for SCHED_FIFO.
// Not a real-time kernel here: the figures are indicative.
#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <thread>

#include "derail/can/message_codec.hpp"
#include "derail/clocks/clocks.hpp"
#include "derail/linux_port/cycle_histogram.hpp"
#include "derail/linux_port/monitor_config.hpp"
#include "derail/linux_port/monitor_setup.hpp"
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/curving_map.hpp"
#include "soak/process_memory.hpp"

using namespace derail;

namespace {

constexpr std::int64_t kPeriod_ns = 5'000'000;

using derail::clocks::monotonic_ns;
using derail::clocks::to_timespec;

bool pin_to_cpu(pthread_t thread, int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<unsigned>(cpu), &set);
  return pthread_setaffinity_np(thread, sizeof set, &set) == 0;
}

// Busy work on another core: what "the other core loaded" means for the measurement.
class CoreLoad {
 public:
  void start(int cpu) {
    thread_ = std::thread([this, cpu] {
      // Normal scheduling even when the loop runs SCHED_FIFO (a thread inherits its creator's policy):
      // a real-time busy loop would starve everything else on that core.
      sched_param sp{};
      if (pthread_setschedparam(pthread_self(), SCHED_OTHER, &sp) != 0)
        fmt::print(stderr, "loop_latency: warning: load thread not set to SCHED_OTHER\n");
      if (!pin_to_cpu(pthread_self(), cpu))
        fmt::print(stderr, "loop_latency: warning: load not pinned to CPU {}\n", cpu);
      std::uint64_t x = 1;
      while (!stop_.load(std::memory_order_relaxed)) {
        for (int i = 0; i < 4096; ++i) x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        sink_.store(x, std::memory_order_relaxed);
      }
    });
  }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  ~CoreLoad() { stop(); }

 private:
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> sink_{0};
};

// A monitor fed as on the bus: speed at 100 Hz, geometry at 20 Hz, preview at 10 Hz; the train
// runs at 300 km/h into an R 3000 m curve with 100 mm cant and stays on it.
class TickWork {
 public:
  explicit TickWork(const monitor::MonitorSettings& s) {
    const linux_port::MapLoadResult m = linux_port::load_curving_map("", s);  // the built-in map
    map_ = m.map ? std::make_unique<monitor::CurvingMap>(*m.map) : nullptr;
    monitor_ = std::make_unique<monitor::CanMonitor>(s, map_.get());
  }
  void tick(std::int64_t now_ns) {
    if (k_ % 2 == 0) monitor_->receive(can::encode(can::VehicleMotion{300.0, 0.0, true, vm_.next()}).frame, now_ns);
    const double curvature_per_m = k_ > 400 ? 1.0 / 3000.0 : 0.0;
    if (k_ % 10 == 0)
      monitor_->receive(
          can::encode(can::TrackGeometry{curvature_per_m, k_ > 400 ? 100.0 : 0.0, true, tg_.next()}).frame, now_ns);
    if (k_ % 20 == 0)
      monitor_->receive(can::encode(can::TrackPreview{1000.0, 1.0 / 3000.0, 100.0, tp_.next()}).frame, now_ns);
    (void)monitor_->tick(now_ns, frames_);
    ++k_;
  }

 private:
  std::unique_ptr<monitor::CurvingMap> map_;
  std::unique_ptr<monitor::CanMonitor> monitor_;
  monitor::TickFrames frames_;
  can::E2eCounter vm_, tg_, tp_;
  long k_ = 0;
};

// Log buckets: 1-2-5 steps from 1 us to 20 ms (the histogram's range).
constexpr std::array<int, 14> kBucketEdges_us{1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000};

// A percentile in the histogram's last bin is only known to be at least that long.
std::string percentile_text(const linux_port::CycleHistogram& h, double p) {
  const std::uint32_t us = h.percentile_us(p);
  return us >= static_cast<std::uint32_t>(linux_port::CycleHistogram::kBins - 1) ? fmt::format(">= {}", us)
                                                                                 : fmt::format("{}", us);
}

void print_histogram(const char* what, const linux_port::CycleHistogram& h, std::int64_t min_ns) {
  fmt::print("{}: {} samples; min {:.1f} us, p50 {} us, p99 {} us, p99.9 {} us, max {:.1f} us\n", what, h.count(),
             static_cast<double>(min_ns) * 1e-3, percentile_text(h, 0.5), percentile_text(h, 0.99),
             percentile_text(h, 0.999), static_cast<double>(h.max_ns()) * 1e-3);
  int lo = 0;
  for (const int hi : kBucketEdges_us) {
    std::uint64_t n = 0;
    for (int us = lo; us < hi; ++us) n += h.bin_count(us);
    if (n > 0 || hi <= 100)
      fmt::print("  {:>6} .. {:>6} us  {:>9}  {:7.3f} %\n", lo, hi, n,
                 h.count() == 0 ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(h.count()));
    lo = hi;
  }
  if (h.max_ns() >= static_cast<std::int64_t>(linux_port::CycleHistogram::kBins) * 1000)
    fmt::print("  (samples of 20 ms or more are counted in the last bucket)\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Wake-up latency of the monitor's 5 ms loop (cyclictest style)"};
  double seconds = 10.0;
  bool do_tick = false, load = false, lock_memory = false;
  int priority = 0, cpu = 0;
  std::string csv;
  app.add_option("--seconds", seconds, "How long to run (0.01 .. 86400 s)")->check(CLI::Range(0.01, 86400.0));
  app.add_flag("--tick", do_tick, "Do a real monitor tick each period (with prediction)");
  app.add_flag("--load", load, "Busy-loop a thread pinned to another core for the run");
  app.add_option("--cpu", cpu, "The CPU the loop is pinned to with --load")->check(CLI::NonNegativeNumber);
  app.add_option("--priority", priority, "SCHED_FIFO priority (1..99); a warning where not permitted")
      ->check(CLI::Range(1, 99));
  app.add_flag("--mlock", lock_memory, "mlockall(MCL_CURRENT | MCL_FUTURE)");
  app.add_option("--csv", csv, "Write the histogram: latency_us,count (1 us bins, non-empty only)");
  CLI11_PARSE(app, argc, argv);

  std::FILE* f = nullptr;  // opened first: a bad --csv fails before the run, not after it
  if (!csv.empty() && (f = std::fopen(csv.c_str(), "w")) == nullptr) {
    fmt::print(stderr, "loop_latency: --csv {}: {}\n", csv, std::strerror(errno));
    return 2;
  }
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  CoreLoad busy;
  if (load) {
    if (cpus < 2) {
      fmt::print(stderr, "loop_latency: --load needs two CPUs, this machine has {}\n", cpus);
      return 2;
    }
    if (cpu >= cpus) {
      fmt::print(stderr, "loop_latency: --cpu {}: only CPUs 0..{} exist\n", cpu, cpus - 1);
      return 2;
    }
  }
  std::unique_ptr<TickWork> work;
  if (do_tick) {
    const linux_port::MonitorSettingsResult s = linux_port::resolve_settings(linux_port::MonitorConfig{});
    if (!s.ok) {
      fmt::print(stderr, "loop_latency: {}\n", s.error);
      return 2;
    }
    const std::int64_t t0 = monotonic_ns();
    work = std::make_unique<TickWork>(s.settings);
    fmt::print("loop_latency: monitor with prediction ready in {:.2f} s\n",
               static_cast<double>(monotonic_ns() - t0) * 1e-9);
  }
  // Pinned after start-up: the curving map is built on every core.
  if (load && !pin_to_cpu(pthread_self(), cpu))
    fmt::print(stderr, "loop_latency: warning: loop not pinned to CPU {}\n", cpu);
  if (lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    fmt::print(stderr, "loop_latency: warning: mlockall failed ({}); running unlocked\n", std::strerror(errno));
  bool fifo = false;
  if (priority > 0) {
    sched_param sp{};
    sp.sched_priority = priority;
    fifo = sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
    if (!fifo)
      fmt::print(stderr, "loop_latency: warning: SCHED_FIFO {} not permitted ({}); normal scheduling\n", priority,
                 std::strerror(errno));
  }
  if (load) busy.start(cpu == 0 ? 1 : 0);
  // Other work on the machine shapes these figures as much as the loop does: say how much there was.
  std::array<double, 3> load_before{};
  const bool have_loadavg = getloadavg(load_before.data(), 3) == 3;

  auto wake = std::make_unique<linux_port::CycleHistogram>();
  auto cycle = std::make_unique<linux_port::CycleHistogram>();
  std::int64_t wake_min_ns = INT64_MAX, cycle_min_ns = INT64_MAX;
  std::uint64_t overruns = 0;
  std::int64_t next = monotonic_ns();
  const std::int64_t end = next + static_cast<std::int64_t>(seconds * 1e9);
  while (next < end) {
    next += kPeriod_ns;
    const timespec deadline = to_timespec(next);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {}
    const std::int64_t woke = monotonic_ns();
    const std::int64_t latency_ns = woke - next;
    wake->add_ns(latency_ns);
    if (latency_ns < wake_min_ns) wake_min_ns = latency_ns;
    // As the monitor does: missed periods are counted and skipped, never caught up.
    while (woke - next >= kPeriod_ns) {
      next += kPeriod_ns;
      ++overruns;
    }
    if (work) {
      work->tick(woke);
      const std::int64_t c = monotonic_ns() - woke;
      cycle->add_ns(c);
      if (c < cycle_min_ns) cycle_min_ns = c;
    }
  }
  busy.stop();

  fmt::print("loop_latency: {:.0f} s of 5 ms periods, {}{}, {}, {}; overruns {}\n", seconds,
             work ? "monitor tick each period" : "no work",
             load ? fmt::format(", CPU {} with CPU {} loaded", cpu, cpu == 0 ? 1 : 0) : std::string(", idle"),
             fifo ? fmt::format("SCHED_FIFO {}", priority) : std::string("SCHED_OTHER"),
             "not a real-time kernel: indicative", overruns);
  std::array<double, 3> load_after{};
  if (have_loadavg && getloadavg(load_after.data(), 3) == 3)
    fmt::print("machine load average (1 min) {:.2f} at the start, {:.2f} at the end, on {} CPUs\n", load_before[0],
               load_after[0], cpus);
  print_histogram("wake-up latency", *wake, wake_min_ns);
  if (work) print_histogram("cycle time (tick work)", *cycle, cycle_min_ns);
  const test::ProcessMemory mem = test::read_process_memory();
  if (mem.ok)
    fmt::print("memory: VmRSS {} kB, RssAnon {} kB, VmHWM {} kB\n", mem.vm_rss_kB, mem.rss_anon_kB, mem.vm_hwm_kB);

  if (f != nullptr) {
    fmt::print(f, "latency_us,count\n");
    for (int us = 0; us < linux_port::CycleHistogram::kBins; ++us)
      if (wake->bin_count(us) > 0) fmt::print(f, "{},{}\n", us, wake->bin_count(us));
    if (std::fclose(f) != 0) {
      fmt::print(stderr, "loop_latency: --csv {}: write failed\n", csv);
      return 1;
    }
  }
  return 0;
}
