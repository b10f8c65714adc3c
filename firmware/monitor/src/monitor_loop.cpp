#include "derail/monitor/monitor_loop.hpp"

#include "derail/can/frame_set.hpp"

namespace derail::monitor {

MonitorLoop::MonitorLoop(LoopCore& monitor, TickClock& clock, const MonitorLoopPorts& ports)
    : monitor_(&monitor), clock_(&clock), ports_(ports) {}

void MonitorLoop::receive(const can::CanFrame& frame, std::int64_t rx_ns) {
  if (can::is_input_message(frame.id)) ++primary_inputs_;
  monitor_->receive(frame, rx_ns);
}

bool MonitorLoop::step() {
  if (!clock_->next_tick(timing_)) return false;
  const std::int64_t now = timing_.now_ns;

  if (ports_.primary != nullptr) {
    primary_inputs_ = 0;
    const std::size_t n = ports_.primary->poll(now, kMaxFramesPerTick, *this);
    counters_.frames_from_primary += n;
    // Only an input frame says the primary input is alive: a paired channel's records on CAN do not.
    if (primary_inputs_ > 0) last_primary_input_ns_ = now;
  }
  bool fallback_is_input = false;
  if (ports_.fallback != nullptr) {
    fallback_is_input = ports_.primary == nullptr || now - last_primary_input_ns_ > kPrimarySilent_ns;
    if (fallback_is_input)
      counters_.frames_from_fallback += ports_.fallback->poll(now, kMaxFramesPerTick, *this);
    else
      ports_.fallback->discard();
  }
  runtime_.can_degraded = ports_.primary != nullptr && ports_.primary->degraded();
  runtime_.dds_input_lost = fallback_is_input && ports_.fallback->input_lost();
  runtime_.tick_overrun = timing_.overrun;
  runtime_.overruns = static_cast<std::uint32_t>(timing_.overruns);
  runtime_.cycle_max_us = static_cast<std::uint32_t>(cycle_max_since_health_ns_ / 1000);
  if (missed_deadlines_ != nullptr && missed_deadlines_->load(std::memory_order_acquire) > 0)
    runtime_.fault = MonitorFault::tick_deadline_missed;
  monitor_->set_runtime_status(runtime_);
  const TickReport& report = monitor_->tick(now, frames_);

  // MH_CycleMaxUs is the longest cycle since the previous health frame (1 Hz), not since start.
  TickContext ctx;
  ctx.time_ns = now;
  ctx.tick = monitor_->counters().ticks;
  ctx.has_health = report.health_due;
  ctx.report = &report;
  ctx.records = monitor_->records_sent();
  if (ctx.has_health) cycle_max_since_health_ns_ = 0;
  for (FrameSink* sink : ports_.sinks)
    if (sink != nullptr) sink->send(frames_, ctx);
  last_cycle_ns_ = clock_->elapsed_in_tick_ns();
  if (last_cycle_ns_ > cycle_max_since_health_ns_) cycle_max_since_health_ns_ = last_cycle_ns_;
  return true;
}

}  // namespace derail::monitor
