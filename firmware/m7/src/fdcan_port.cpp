#include "derail/m7/fdcan_port.hpp"

#include <array>

#include "derail/can/error_frame.hpp"
#include "derail/can/frame_set.hpp"

namespace derail::m7 {

namespace ef = can::error_frame;

// The default layout's filter list holds every input id (one word each) before the Rx FIFO.
static_assert(can::kInputMessageIds.size() * 4 <= FdcanLayout{}.rx_fifo_byte - FdcanLayout{}.filters_byte,
              "the standard id filter list overlaps the Rx FIFO");

FdcanPort::FdcanPort(fdcan::Registers& regs, volatile std::uint32_t* message_ram, const FdcanLayout& layout,
                     ReceiveClock clock)
    : regs_(&regs), message_ram_(message_ram), layout_(layout), clock_(clock) {}

void FdcanPort::start() {
  // The monitor's input ids, one dual-id filter element each (both ids the same), into FIFO 0.
  std::uint32_t n = 0;
  for (const std::uint32_t id : can::kInputMessageIds)
    message_ram_[layout_.filters_byte / 4 + n++] = fdcan::standard_filter_dual(id, id);
  regs_->SIDFC = fdcan::sidfc(layout_.filters_byte, n);
  regs_->XIDFC = 0;
  regs_->GFC = fdcan::kGfcRejectAll;  // everything else (and every remote frame) rejected in hardware
  regs_->RXF0C = fdcan::rxf0c(layout_.rx_fifo_byte, layout_.rx_fifo_elements);  // blocking mode
  regs_->RXESC = fdcan::kEsc8Bytes;
  regs_->TXBC = fdcan::txbc(layout_.tx_fifo_byte, layout_.tx_fifo_elements);  // FIFO, no dedicated buffers
  regs_->TXESC = fdcan::kEsc8Bytes;
  regs_->TXEFC = 0;  // no Tx event FIFO
  regs_->ILS = 0;    // everything on line 0
  regs_->IE = fdcan::kIrRf0n | fdcan::kIrRf0l | fdcan::kIrEw | fdcan::kIrEp | fdcan::kIrBo;
  regs_->ILE = fdcan::kIleEint0;
  regs_->CCCR = regs_->CCCR & ~(fdcan::kCccrFdoe | fdcan::kCccrCce | fdcan::kCccrInit);  // classic CAN, on the bus
}

void FdcanPort::on_interrupt() {
  const std::uint32_t ir = regs_->IR;
  regs_->IR = ir;  // write 1 to clear: what arrives from here on raises it again
  if ((ir & (fdcan::kIrEw | fdcan::kIrEp | fdcan::kIrBo)) != 0) {
    latched_psr_.fetch_or(regs_->PSR & (fdcan::kPsrEw | fdcan::kPsrEp | fdcan::kPsrBo), std::memory_order_relaxed);
  }
  const std::uint32_t status = regs_->RXF0S;
  if ((ir & fdcan::kIrRf0l) != 0 || (status & fdcan::kRxf0sLost) != 0) {
    fifo_lost_.store(fifo_lost_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
  const std::uint32_t fill = fdcan::rxf0s_fill_level(status);
  if (fill == 0) return;
  const std::int64_t now = clock_();
  std::uint32_t index = fdcan::rxf0s_get_index(status);
  std::uint32_t received = 0, skipped = 0;
  for (std::uint32_t k = 0; k < fill; ++k) {
    if (k > 0) index = (index + 1) % layout_.rx_fifo_elements;
    const fdcan::RxElement e = fdcan::read_rx_element(element(layout_.rx_fifo_byte, index));
    if (e.kind != fdcan::RxKind::classic) {
      ++skipped;
    } else if (ring_.try_push(Received{e.frame, now})) {
      ++received;
    }
  }
  // Acknowledging the last element read frees it and every element before it.
  regs_->RXF0A = index;
  received_.store(received_.load(std::memory_order_relaxed) + received, std::memory_order_relaxed);
  not_classic_.store(not_classic_.load(std::memory_order_relaxed) + skipped, std::memory_order_relaxed);
}

std::size_t FdcanPort::poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) {
  (void)now_ns;  // everything in the ring was received before this tick's poll
  update_bus_state();
  std::size_t delivered = 0;
  Received r{};
  while (delivered < max_frames && ring_.try_pop(r)) {
    to.receive(r.frame, r.rx_ns);
    ++delivered;
  }
  return delivered;
}

void FdcanPort::error_frame(std::uint32_t error_class, std::uint8_t controller_bits, std::uint32_t ecr) {
  std::array<std::uint8_t, 8> data{};
  data[1] = controller_bits;
  data[6] = fdcan::ecr_tec(ecr);
  data[7] = fdcan::ecr_rec(ecr);
  controller_.on_error_frame(error_class | ef::kClassCounters, data, 8);
}

void FdcanPort::update_bus_state() {
  const std::uint32_t psr = regs_->PSR;
  const std::uint32_t ecr = regs_->ECR;
  const std::uint32_t seen = latched_psr_.exchange(0, std::memory_order_relaxed);
  const bool bus_off_now = (psr & fdcan::kPsrBo) != 0;
  const bool was_bus_off = controller_.state() == can::ControllerState::bus_off;
  // A bus-off since the last tick, even one already recovered from, is reported first.
  if (!was_bus_off && (bus_off_now || (seen & fdcan::kPsrBo) != 0)) error_frame(ef::kClassBusOff, 0, ecr);
  if (bus_off_now) {
    if ((regs_->CCCR & fdcan::kCccrInit) != 0) {
      regs_->CCCR = regs_->CCCR & ~fdcan::kCccrInit;  // start the recovery
      ++counters_.restarts;
    }
    return;
  }
  if (controller_.state() == can::ControllerState::bus_off) error_frame(ef::kClassRestarted, 0, ecr);
  // Error passive or warning now, per counter as SocketCAN reports it; else active.
  const bool tx_passive = fdcan::ecr_tec(ecr) > 127;
  const bool rx_passive = (ecr & fdcan::kEcrRp) != 0;
  can::ControllerState target = can::ControllerState::active;
  std::uint8_t bits = ef::kCtrlActive;
  if ((psr & fdcan::kPsrEp) != 0) {
    target = can::ControllerState::passive;
    bits = static_cast<std::uint8_t>((tx_passive ? ef::kCtrlTxPassive : 0) |
                                     (rx_passive || !tx_passive ? ef::kCtrlRxPassive : 0));
  } else if ((psr & fdcan::kPsrEw) != 0) {
    target = can::ControllerState::warning;
    bits = static_cast<std::uint8_t>((fdcan::ecr_tec(ecr) >= 96 ? ef::kCtrlTxWarning : 0) |
                                     (fdcan::ecr_rec(ecr) >= 96 || fdcan::ecr_tec(ecr) < 96 ? ef::kCtrlRxWarning : 0));
  }
  // NOLINTNEXTLINE(readability-suspicious-call-argument): the class is kClassController, the bits are bits
  if (target != controller_.state()) error_frame(ef::kClassController, bits, ecr);
}

void FdcanPort::send(const monitor::TickFrames& frames, const monitor::TickContext& tick) {
  (void)tick;
  const std::uint32_t status = regs_->TXFQS;
  std::uint32_t free = (status & fdcan::kTxfqsFull) != 0 ? 0 : (status & 0x3Fu);
  std::uint32_t put = fdcan::txfqs_put_index(status);
  std::uint32_t requests = 0;
  for (int i = 0; i < frames.count; ++i) {
    if (free == 0) {
      ++counters_.tx_dropped;
      continue;
    }
    fdcan::write_tx_element(frames.frame[static_cast<unsigned>(i)], element(layout_.tx_fifo_byte, put));
    requests |= 1u << put;
    put = (put + 1) % layout_.tx_fifo_elements;
    --free;
    ++counters_.sent;
  }
  // Consecutive buffers from the put index, requested at once: the FIFO takes them in this order.
  if (requests != 0) regs_->TXBAR = requests;
}

FdcanCounters FdcanPort::counters() const {
  FdcanCounters c = counters_;
  c.received = received_.load(std::memory_order_relaxed);
  c.ring_full = static_cast<std::uint32_t>(ring_.full_rejections());
  c.fifo_lost = fifo_lost_.load(std::memory_order_relaxed);
  c.not_classic = not_classic_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace derail::m7
