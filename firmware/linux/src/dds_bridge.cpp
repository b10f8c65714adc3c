#include "derail/linux_port/dds_bridge.hpp"

#include <array>
#include <chrono>

#include "derail/can/frame_set.hpp"
#include "derail/dds/can_conversion.hpp"

namespace derail::linux_port {
namespace {
constexpr auto kPollPeriod = std::chrono::milliseconds(1);
constexpr std::size_t kFramesPerSample = 4;  // at most: the preview and the class only when valid
}  // namespace

dds::DdsStatus DdsBridge::open(const dds::Domain& domain, bool take_inputs) {
  take_inputs_ = take_inputs;
  if (const dds::DdsStatus s = participant_.open(domain); s != dds::DdsStatus::ok) return s;
  if (take_inputs_) {
    if (const dds::DdsStatus s = reader_.open(participant_); s != dds::DdsStatus::ok) return s;
  }
  if (const dds::DdsStatus s = status_writer_.open(participant_); s != dds::DdsStatus::ok) return s;
  if (const dds::DdsStatus s = alert_writer_.open(participant_); s != dds::DdsStatus::ok) return s;
  return health_writer_.open(participant_);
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
  participant_.close();
}

DdsBridgeCounters DdsBridge::counters() const {
  DdsBridgeCounters c;
  c.inputs_taken = inputs_taken_.load(std::memory_order_relaxed);
  c.inputs_rejected = inputs_rejected_.load(std::memory_order_relaxed);
  c.input_frames_dropped = input_frames_dropped_.load(std::memory_order_relaxed);
  c.output_ticks_dropped = output_ticks_dropped_.load(std::memory_order_relaxed);
  c.status_written = status_written_.load(std::memory_order_relaxed);
  c.alerts_written = alerts_written_.load(std::memory_order_relaxed);
  c.health_written = health_written_.load(std::memory_order_relaxed);
  c.write_failures = write_failures_.load(std::memory_order_relaxed);
  return c;
}

void DdsBridge::run() {
  auto next = std::chrono::steady_clock::now();
  while (!stop_.load(std::memory_order_relaxed)) {
    if (take_inputs_) poll_inputs();
    publish_outputs();
    next += kPollPeriod;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;  // no catching up after a stall
    std::this_thread::sleep_until(next);
  }
  publish_outputs();  // what the 200 Hz thread left
}

void DdsBridge::poll_inputs() {
  std::array<dds::TrackInput, 16> batch{};
  for (;;) {
    const dds::TakeResult got = reader_.take(batch);
    for (std::size_t i = 0; i < got.count; ++i) {
      inputs_taken_.fetch_add(1, std::memory_order_relaxed);
      dds::CanInputMessages msgs;
      if (dds::to_can(batch[i], msgs) != can::RejectReason::none) {
        inputs_rejected_.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      // Only the producer adds, so the room seen here can only grow until the pushes.
      if (ring::SpscRing<can::CanFrame, kInputRing>::capacity() - inputs_.size() < kFramesPerSample) {
        input_frames_dropped_.fetch_add(kFramesPerSample, std::memory_order_relaxed);
        continue;
      }
      // The bridge is the sender on the monitor's side: its own consecutive alive counters.
      msgs.motion.counter = vm_counter_.next();
      msgs.geometry.counter = tg_counter_.next();
      (void)inputs_.try_push(can::encode(msgs.motion).frame);
      (void)inputs_.try_push(can::encode(msgs.geometry).frame);
      if (msgs.preview_valid) {
        msgs.preview.counter = tp_counter_.next();
        (void)inputs_.try_push(can::encode(msgs.preview).frame);
      }
      if (msgs.quality_valid) {
        msgs.quality.counter = tq_counter_.next();
        (void)inputs_.try_push(can::encode(msgs.quality).frame);
      }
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
  const dds::OutputStamp stamp{tick.tick, tick.time_ns};
  dds::CanStatusMessages status;
  status.limits = limits_;    // the latest DerailmentLimits (sent once a second)
  status.quality = quality_;  // the latest TrackQualityInForce (sent once a second)
  unsigned status_parts = 0;
  auto count_write = [this](dds::DdsStatus s, std::atomic<std::uint64_t>& ok) {
    if (s == dds::DdsStatus::ok) ok.fetch_add(1, std::memory_order_relaxed);
    else write_failures_.fetch_add(1, std::memory_order_relaxed);
  };
  for (int i = 0; i < tick.frames.count; ++i) {
    const can::CanFrame& f = tick.frames.frame[static_cast<std::size_t>(i)];
    switch (f.id) {
      case static_cast<std::uint32_t>(can::MessageId::derailment_status):
        if (can::decode(f, rx_status_, status.status).accepted()) status_parts |= 1U;
        break;
      case static_cast<std::uint32_t>(can::MessageId::derailment_wheels_a):
        if (can::decode(f, rx_wheels_a_, status.wheels_a).accepted()) status_parts |= 2U;
        break;
      case static_cast<std::uint32_t>(can::MessageId::derailment_wheels_b):
        if (can::decode(f, rx_wheels_b_, status.wheels_b).accepted()) status_parts |= 4U;
        break;
      case static_cast<std::uint32_t>(can::MessageId::axle_forces):
        if (can::decode(f, rx_axles_, status.axles).accepted()) status_parts |= 8U;
        break;
      case static_cast<std::uint32_t>(can::MessageId::derailment_criteria_a):
        if (can::decode(f, rx_criteria_a_, status.criteria_a).accepted()) status_parts |= 16U;
        break;
      case static_cast<std::uint32_t>(can::MessageId::derailment_criteria_b):
        if (can::decode(f, rx_criteria_b_, status.criteria_b).accepted()) status_parts |= 32U;
        break;
      case static_cast<std::uint32_t>(can::MessageId::derailment_limits):
        if (can::decode(f, rx_limits_, status.limits).accepted()) limits_ = status.limits;
        break;
      case static_cast<std::uint32_t>(can::MessageId::track_quality_in_force):
        if (can::decode(f, rx_quality_, status.quality).accepted()) quality_ = status.quality;
        break;
      case static_cast<std::uint32_t>(can::MessageId::derailment_alert): {
        can::DerailmentAlert alert;
        if (can::decode(f, rx_alert_, alert).accepted())
          count_write(alert_writer_.write(dds::to_dds(alert, stamp)), alerts_written_);
        break;
      }
      case static_cast<std::uint32_t>(can::MessageId::monitor_health): {
        can::MonitorHealth health;
        if (can::decode(f, rx_health_, health).accepted()) {
          dds::HealthExtras extras;
          extras.cycle_p50_us = tick.cycle_p50_us;
          extras.cycle_p99_us = tick.cycle_p99_us;
          extras.dds_input_lost = take_inputs_ ? reader_.counters().input_lost_events() : 0U;
          count_write(health_writer_.write(dds::to_dds(health, extras, stamp)), health_written_);
        }
        break;
      }
      default:
        break;
    }
  }
  if (status_parts == 63U) count_write(status_writer_.write(dds::to_dds(status, stamp)), status_written_);
}

}  // namespace derail::linux_port
