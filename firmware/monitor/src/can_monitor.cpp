#include "derail/monitor/can_monitor.hpp"

namespace derail::monitor {

void CanMonitor::receive(const can::CanFrame& frame, std::int64_t rx_ns) {
  switch (input_.decode(frame, sample_)) {
    case CanInput::sample: monitor_.receive(sample_, rx_ns); break;
    case CanInput::rejected: monitor_.reject(rx_ns); break;
    case CanInput::not_an_input: break;  // a paired channel's record: no input of this monitor
  }
}

const TickReport& CanMonitor::tick(std::int64_t now_ns, TickFrames& out) {
  const TickReport& r = monitor_.tick(now_ns);
  output_.frames(r, out);
  monitor_.count_sent(static_cast<std::uint64_t>(out.count));
  return r;
}

}  // namespace derail::monitor
