#include "derail/linux_port/dds_bridge.hpp"

#include <array>
#include <chrono>

#include "derail/linux_port/dds_samples.hpp"

namespace derail::linux_port {
namespace {
constexpr auto kPollPeriod = std::chrono::milliseconds(1);
}  // namespace

dds::DdsStatus DdsBridge::open(const dds::Domain& domain, dds::Naming naming, bool take_inputs, bool publish_outputs) {
  take_inputs_ = take_inputs;
  publish_outputs_ = publish_outputs;
  if (const dds::DdsStatus s = participant_.open(domain, naming); s != dds::DdsStatus::ok) return s;
  if (take_inputs_) {
    if (const dds::DdsStatus s = reader_.open(participant_); s != dds::DdsStatus::ok) return s;
  }
  if (!publish_outputs_) return dds::DdsStatus::ok;
  if (const dds::DdsStatus s = status_writer_.open(participant_); s != dds::DdsStatus::ok) return s;
  if (const dds::DdsStatus s = alert_writer_.open(participant_); s != dds::DdsStatus::ok) return s;
  return health_writer_.open(participant_);
}

dds::DdsStatus DdsBridge::open_pair(monitor::PairRole role) {
  if (const dds::DdsStatus s = check_writer_.open(participant_, check_topic(role)); s != dds::DdsStatus::ok) return s;
  if (const dds::DdsStatus s = check_reader_.open(participant_, check_topic(monitor::other_role(role)));
      s != dds::DdsStatus::ok)
    return s;
  paired_ = true;
  return dds::DdsStatus::ok;
}

void DdsBridge::start() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
}

void DdsBridge::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  reader_.close();
  status_writer_.close();
  alert_writer_.close();
  health_writer_.close();
  check_reader_.close();
  check_writer_.close();
  participant_.close();
}

DdsBridgeCounters DdsBridge::counters() const {
  DdsBridgeCounters c;
  c.inputs_taken = inputs_taken_.load(std::memory_order_relaxed);
  c.inputs_dropped = inputs_dropped_.load(std::memory_order_relaxed);
  c.output_ticks_dropped = output_ticks_dropped_.load(std::memory_order_relaxed);
  c.status_written = status_written_.load(std::memory_order_relaxed);
  c.alerts_written = alerts_written_.load(std::memory_order_relaxed);
  c.health_written = health_written_.load(std::memory_order_relaxed);
  c.write_failures = write_failures_.load(std::memory_order_relaxed);
  c.records_written = records_written_.load(std::memory_order_relaxed);
  c.records_read = records_read_.load(std::memory_order_relaxed);
  c.records_dropped = records_dropped_.load(std::memory_order_relaxed);
  c.record_write_failures = record_write_failures_.load(std::memory_order_relaxed);
  return c;
}

void DdsBridge::run() {
  auto next = std::chrono::steady_clock::now();
  while (!stop_.load(std::memory_order_relaxed)) {
    if (take_inputs_) poll_inputs();
    if (paired_) poll_records();
    publish_outputs();
    if (paired_) publish_records();
    next += kPollPeriod;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;  // no catching up after a stall
    std::this_thread::sleep_until(next);
  }
  publish_outputs();  // what the 200 Hz thread left
  if (paired_) publish_records();
}

void DdsBridge::poll_inputs() {
  std::array<dds::TrackInput, 16> batch{};
  for (;;) {
    const dds::TakeResult got = reader_.take(batch);
    for (std::size_t i = 0; i < got.count; ++i) {
      inputs_taken_.fetch_add(1, std::memory_order_relaxed);
      if (!inputs_.try_push(input_sample(batch[i]))) inputs_dropped_.fetch_add(1, std::memory_order_relaxed);
    }
    if (got.status != dds::DdsStatus::ok || got.count < batch.size()) break;
  }
  // After the take: a sample just taken resets the deadline verdict.
  input_lost_.store(dds::is_input_lost(reader_.input_state()), std::memory_order_release);
}

void DdsBridge::publish_outputs() {
  DdsOutputTick tick;
  while (outputs_.try_pop(tick)) publish_tick(tick);
}

void DdsBridge::publish_tick(const DdsOutputTick& tick) {
  auto count_write = [this](dds::DdsStatus s, std::atomic<std::uint64_t>& ok) {
    if (s == dds::DdsStatus::ok)
      ok.fetch_add(1, std::memory_order_relaxed);
    else
      write_failures_.fetch_add(1, std::memory_order_relaxed);
  };
  count_write(status_writer_.write(tick.status), status_written_);
  if (tick.alert_due) count_write(alert_writer_.write(tick.alert), alerts_written_);
  if (tick.health_due) {
    dds::MonitorHealth health = tick.health;
    health.dds_input_lost = take_inputs_ ? reader_.counters().input_lost_events() : 0U;
    count_write(health_writer_.write(health), health_written_);
  }
}

void DdsBridge::poll_records() {
  std::array<dds::ChannelCheck, kRecordRingIn> batch{};
  for (;;) {
    const dds::TakeResult got = check_reader_.take(batch);
    for (std::size_t i = 0; i < got.count; ++i) {
      records_read_.fetch_add(1, std::memory_order_relaxed);
      if (!records_in_.try_push(channel_check(batch[i]))) records_dropped_.fetch_add(1, std::memory_order_relaxed);
    }
    if (got.status != dds::DdsStatus::ok || got.count < batch.size()) break;
  }
}

void DdsBridge::publish_records() {
  monitor::ChannelCheck record;
  while (records_out_.try_pop(record)) {
    if (check_writer_.write(check_sample(record)) == dds::DdsStatus::ok)
      records_written_.fetch_add(1, std::memory_order_relaxed);
    else
      record_write_failures_.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace derail::linux_port
