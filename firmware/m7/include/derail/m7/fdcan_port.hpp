#pragma once
// The CAN port on a real peripheral: an M_CAN controller (the STM32H7's FDCAN; register model in
// fdcan.hpp), classic CAN, interrupt-driven.
//  - Receive: the board's interrupt handler calls on_interrupt(), which drains the controller's Rx
//    FIFO 0 into a fixed lock-free ring (ring::SpscRing: the interrupt is its only producer), each
//    frame stamped with the board's clock; the tick's poll() is its only consumer. Only the
//    monitor's input ids (can::kInputMessageIds) reach the FIFO (hardware filters; remote and extended frames are
//    rejected there too, as the Linux port's socket filter does). FD, remote or extended frames
//    that arrive anyway are counted and skipped, like the log port's.
//  - Transmit: send() puts the tick's frames into the Tx FIFO from its put index and requests them
//    with one TXBAR write; when the FIFO has no room the rest are dropped and counted.
//  - Bus state: error warning, error passive and bus-off (PSR, latched by their interrupts so that
//    a bus-off and its recovery between two ticks are not missed) become the error frames SocketCAN
//    would deliver and go into a can::ControllerMonitor: degraded() is the same contract as on
//    Linux and in a replayed log (DS_Flags bit 6). After a bus-off the controller is restarted
//    (INIT cleared: the recovery sequence of 128 x 11 recessive bits follows).
// Written against the register block alone: a board port supplies the addresses, the clock and the
// interrupt hookup (boards/), and a host test runs it against a register block in plain memory.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/controller_state.hpp"
#include "derail/m7/can_port.hpp"
#include "derail/m7/fdcan.hpp"
#include "derail/ring/spsc_ring.hpp"

namespace derail::m7 {

// Where the port's sections lie in the controller's message RAM (byte offsets from its start, as
// the configuration registers take them) and how many elements each has.
struct FdcanLayout {
  std::uint32_t filters_byte = 0x000;   // standard id filter list: one word per input id (4 words)
  std::uint32_t rx_fifo_byte = 0x010;   // Rx FIFO 0, 16 bytes per element
  std::uint32_t rx_fifo_elements = 32;  // 1..64
  std::uint32_t tx_fifo_byte = 0x210;   // Tx FIFO, 16 bytes per element
  std::uint32_t tx_fifo_elements = 16;  // 1..32: more than a tick's frames (TickFrames)
};

struct FdcanCounters {
  std::uint32_t received = 0;     // frames put into the ring
  std::uint32_t ring_full = 0;    // frames lost because the tick did not keep up
  std::uint32_t fifo_lost = 0;    // Rx FIFO 0 overflows the controller reported (RF0L)
  std::uint32_t not_classic = 0;  // FD, remote or extended frames skipped
  std::uint32_t sent = 0;         // frames requested for transmission
  std::uint32_t tx_dropped = 0;   // frames the Tx FIFO had no room for
  std::uint32_t restarts = 0;     // recoveries from bus-off requested
};

class FdcanPort final : public CanPort {
 public:
  // The board's time base for receive stamps (the tick clock's: SysTickClock::now_ns).
  using ReceiveClock = std::int64_t (*)();
  // 128 frames: more than two ticks of a saturated 1 Mbit/s bus (about 43 frames a tick).
  static constexpr std::size_t kRingFrames = 128;

  FdcanPort(fdcan::Registers& regs, volatile std::uint32_t* message_ram, const FdcanLayout& layout, ReceiveClock clock);

  // Configures the filters, the FIFOs, 8-byte elements and the interrupts (line 0: new message,
  // message lost, warning, passive, bus-off), then leaves INIT. The board has put the controller
  // into INIT with CCE and set the bit timing (NBTP) before: it knows its kernel clock.
  void start();

  // The receive interrupt: drains Rx FIFO 0 into the ring and latches bus-state changes. The only
  // producer of the ring.
  void on_interrupt();

  // CanPort, on the tick: the only consumer of the ring.
  std::size_t poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) override;
  bool degraded() const override { return controller_.degraded(); }
  void send(const monitor::TickFrames& frames, const monitor::TickContext& tick) override;
  std::uint64_t dropped() const override { return counters_.tx_dropped; }

  // A snapshot (the interrupt's counters may move on meanwhile).
  FdcanCounters counters() const;
  const can::ControllerMonitor& controller() const { return controller_; }

 private:
  struct Received {
    can::CanFrame frame;
    std::int64_t rx_ns;
  };
  volatile std::uint32_t* element(std::uint32_t section_byte, std::uint32_t index) const {
    return message_ram_ + section_byte / 4 + index * fdcan::kElementWords;
  }
  // Turns the controller's state into SocketCAN error frames for the ControllerMonitor.
  void update_bus_state();
  void error_frame(std::uint32_t error_class, std::uint8_t controller_bits, std::uint32_t ecr);

  fdcan::Registers* regs_;
  volatile std::uint32_t* message_ram_;
  FdcanLayout layout_;
  ReceiveClock clock_;
  ring::SpscRing<Received, kRingFrames> ring_;
  // Written by the interrupt, read by the tick.
  std::atomic<std::uint32_t> latched_psr_{0};
  std::atomic<std::uint32_t> received_{0};
  std::atomic<std::uint32_t> fifo_lost_{0};
  std::atomic<std::uint32_t> not_classic_{0};
  // The tick's own.
  FdcanCounters counters_;
  can::ControllerMonitor controller_;
};

}  // namespace derail::m7
