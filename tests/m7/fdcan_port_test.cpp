// FdcanPort against a fake M_CAN: a register block and a message RAM in ordinary memory, the test
// playing the controller's part (filling the Rx FIFO, setting the status registers). Covers the
// element layouts, the configuration, the interrupt's drain into the ring, the tick's poll, the Tx
// FIFO and the bus state reaching can::ControllerMonitor.
#include "derail/m7/fdcan_port.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "derail/can/frame_set.hpp"

using namespace derail;
using namespace derail::m7;

namespace {

std::int64_t fake_now_ns = 0;
std::int64_t fake_clock() { return fake_now_ns; }

struct Collect final : monitor::FrameReceiver {
  std::vector<std::pair<can::CanFrame, std::int64_t>> got;
  void receive(const can::CanFrame& f, std::int64_t rx_ns) override { got.emplace_back(f, rx_ns); }
  void receive(const monitor::InputSample&, std::int64_t) override { ADD_FAILURE() << "a CAN port delivered a sample"; }
  void receive(const monitor::ChannelCheck&, std::int64_t) override {
    ADD_FAILURE() << "a CAN port delivered a record";
  }
};

can::CanFrame frame(std::uint32_t id, std::uint8_t dlc, std::uint8_t first) {
  can::CanFrame f;
  f.id = id;
  f.dlc = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(first + i);
  return f;
}

struct FakeController {
  fdcan::Registers regs{};
  std::array<std::uint32_t, 2560> ram{};  // the STM32H7's 10 KiB message RAM
  FdcanLayout layout;
  FdcanPort port{regs, ram.data(), layout, &fake_clock};

  volatile std::uint32_t* rx_element(std::uint32_t i) { return ram.data() + layout.rx_fifo_byte / 4 + i * 4; }
  volatile std::uint32_t* tx_element(std::uint32_t i) { return ram.data() + layout.tx_fifo_byte / 4 + i * 4; }
  // The controller received `frames` into FIFO 0 from `get` on and raised RF0N.
  void receive(const std::vector<can::CanFrame>& frames, std::uint32_t get) {
    std::uint32_t i = get;
    for (const can::CanFrame& f : frames) {
      fdcan::write_tx_element(f, rx_element(i));  // word 0/1 and the data as the Rx element has them
      i = (i + 1) % layout.rx_fifo_elements;
    }
    regs.RXF0S = static_cast<std::uint32_t>(frames.size()) | (get << 8) | (i << 16);
    regs.IR = fdcan::kIrRf0n;
  }
};

TEST(FdcanElements, ReadsAClassicStandardFrame) {
  std::array<std::uint32_t, 4> e{0x110u << 18, 8u << 16 | 0x1234u, 0x44332211u, 0x88776655u};
  const fdcan::RxElement r = fdcan::read_rx_element(e.data());
  ASSERT_EQ(r.kind, fdcan::RxKind::classic);
  EXPECT_EQ(r.frame.id, 0x110u);
  EXPECT_EQ(r.frame.dlc, 8);
  EXPECT_EQ(r.frame.data, (std::array<std::uint8_t, 8>{0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88}));
}

TEST(FdcanElements, ShortAndOverlongDlcAndOtherKinds) {
  std::array<std::uint32_t, 4> e{0x121u << 18, 3u << 16, 0xDDCCBBAAu, 0xFFFFFFFFu};
  fdcan::RxElement r = fdcan::read_rx_element(e.data());
  EXPECT_EQ(r.frame.dlc, 3);
  EXPECT_EQ(r.frame.data, (std::array<std::uint8_t, 8>{0xAA, 0xBB, 0xCC, 0, 0, 0, 0, 0}));  // nothing past the DLC
  e[1] = 12u << 16;  // a classic DLC above 8 still carries 8 bytes
  EXPECT_EQ(fdcan::read_rx_element(e.data()).frame.dlc, 8);
  e[0] = fdcan::kElementXtd | 0x1ABCDEFu;
  EXPECT_EQ(fdcan::read_rx_element(e.data()).kind, fdcan::RxKind::extended);
  e[0] = fdcan::kElementRtr | (0x110u << 18);
  EXPECT_EQ(fdcan::read_rx_element(e.data()).kind, fdcan::RxKind::remote);
  e[0] = 0x110u << 18;
  e[1] = fdcan::kElementFdf | (8u << 16);
  EXPECT_EQ(fdcan::read_rx_element(e.data()).kind, fdcan::RxKind::fd);
}

TEST(FdcanElements, WritesATxElement) {
  std::array<std::uint32_t, 4> e{};
  fdcan::write_tx_element(frame(0x210, 8, 1), e.data());
  EXPECT_EQ(e[0], 0x210u << 18);
  EXPECT_EQ(e[1], 8u << 16);  // no event, marker 0, classic
  EXPECT_EQ(e[2], 0x04030201u);
  EXPECT_EQ(e[3], 0x08070605u);
  fdcan::write_tx_element(frame(0x7FF, 2, 0xA0), e.data());
  EXPECT_EQ(e[0], 0x7FFu << 18);
  EXPECT_EQ(e[2], 0x0000A1A0u);
  EXPECT_EQ(e[3], 0u);
}

TEST(FdcanPort, StartConfiguresFiltersFifosAndInterrupts) {
  FakeController c;
  c.regs.CCCR = fdcan::kCccrInit | fdcan::kCccrCce;
  c.port.start();
  EXPECT_EQ(c.regs.CCCR & (fdcan::kCccrInit | fdcan::kCccrCce | fdcan::kCccrFdoe), 0u);
  EXPECT_EQ(c.regs.SIDFC,
            fdcan::sidfc(c.layout.filters_byte, static_cast<std::uint32_t>(can::kInputMessageIds.size())));
  for (std::size_t i = 0; i < can::kInputMessageIds.size(); ++i) {
    const std::uint32_t id = can::kInputMessageIds[i];
    EXPECT_EQ(c.ram[c.layout.filters_byte / 4 + i], (1u << 30) | (1u << 27) | (id << 16) | id);
  }
  EXPECT_EQ(c.regs.GFC, fdcan::kGfcRejectAll);
  EXPECT_EQ(c.regs.RXF0C, c.layout.rx_fifo_byte | (c.layout.rx_fifo_elements << 16));
  EXPECT_EQ(c.regs.TXBC, c.layout.tx_fifo_byte | (c.layout.tx_fifo_elements << 24));
  EXPECT_EQ(c.regs.IE, fdcan::kIrRf0n | fdcan::kIrRf0l | fdcan::kIrEw | fdcan::kIrEp | fdcan::kIrBo);
  EXPECT_EQ(c.regs.ILE, fdcan::kIleEint0);
}

TEST(FdcanPort, InterruptDrainsTheFifoAcrossItsEndAndThePollDeliversInOrder) {
  FakeController c;
  fake_now_ns = 5'000'000;
  const std::vector<can::CanFrame> sent{frame(0x110, 8, 0), frame(0x120, 8, 10), frame(0x121, 8, 20)};
  c.receive(sent, c.layout.rx_fifo_elements - 2);  // elements 30, 31, 0
  c.port.on_interrupt();
  EXPECT_EQ(c.regs.RXF0A, 0u);           // the last element read acknowledges all three
  EXPECT_EQ(c.regs.IR, fdcan::kIrRf0n);  // written back: cleared
  EXPECT_EQ(c.port.counters().received, 3u);

  Collect to;
  EXPECT_EQ(c.port.poll(10'000'000, 2, to), 2u);  // at most max_frames a tick
  EXPECT_EQ(c.port.poll(10'000'000, 1024, to), 1u);
  ASSERT_EQ(to.got.size(), 3u);
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(to.got[i].first, sent[i]);
    EXPECT_EQ(to.got[i].second, 5'000'000);  // stamped by the interrupt, on the board's clock
  }
  EXPECT_FALSE(c.port.degraded());
}

TEST(FdcanPort, FramesTheFrameSetCannotCarryAreCountedAndSkipped) {
  FakeController c;
  c.receive({frame(0x110, 8, 0), frame(0x120, 8, 0)}, 0);
  c.rx_element(0)[0] = c.rx_element(0)[0] | fdcan::kElementRtr;
  c.rx_element(1)[1] = c.rx_element(1)[1] | fdcan::kElementFdf;
  c.regs.RXF0S = c.regs.RXF0S | fdcan::kRxf0sLost;
  c.port.on_interrupt();
  Collect to;
  EXPECT_EQ(c.port.poll(0, 1024, to), 0u);
  EXPECT_EQ(c.port.counters().not_classic, 2u);
  EXPECT_EQ(c.port.counters().fifo_lost, 1u);
}

TEST(FdcanPort, AFullRingDropsAndCounts) {
  FakeController c;
  const std::size_t bursts = FdcanPort::kRingFrames / 16 + 1;
  for (std::size_t b = 0; b < bursts; ++b) {
    c.receive(std::vector<can::CanFrame>(16, frame(0x110, 8, static_cast<std::uint8_t>(b))), 0);
    c.port.on_interrupt();
  }
  EXPECT_EQ(c.port.counters().received, FdcanPort::kRingFrames);
  EXPECT_EQ(c.port.counters().ring_full, bursts * 16 - FdcanPort::kRingFrames);
  Collect to;
  EXPECT_EQ(c.port.poll(0, 1024, to), FdcanPort::kRingFrames);
}

TEST(FdcanPort, SendFillsTheTxFifoFromItsPutIndexAndDropsWhatDoesNotFit) {
  FakeController c;
  monitor::TickFrames frames;
  for (int i = 0; i < 4; ++i)
    frames.frame[static_cast<unsigned>(i)] =
        frame(0x210u + static_cast<std::uint32_t>(i), 8, static_cast<std::uint8_t>(i));
  frames.count = 4;
  const std::uint32_t put = c.layout.tx_fifo_elements - 1;  // wraps after the first
  c.regs.TXFQS = 16u | (put << 16);                         // 16 free
  c.port.send(frames, {});
  EXPECT_EQ(c.regs.TXBAR, (1u << put) | 0x7u);
  for (std::uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(c.tx_element((put + i) % c.layout.tx_fifo_elements)[0], (0x210u + i) << 18);
  }
  EXPECT_EQ(c.port.dropped(), 0u);

  c.regs.TXBAR = 0;
  c.regs.TXFQS = 2u | (3u << 16);  // room for two
  c.port.send(frames, {});
  EXPECT_EQ(c.regs.TXBAR, (1u << 3) | (1u << 4));
  EXPECT_EQ(c.port.dropped(), 2u);
  c.regs.TXBAR = 0;
  c.regs.TXFQS = fdcan::kTxfqsFull;
  c.port.send(frames, {});
  EXPECT_EQ(c.regs.TXBAR, 0u);
  EXPECT_EQ(c.port.dropped(), 6u);
  EXPECT_EQ(c.port.counters().sent, 6u);
}

// Error warning alone (a counter at 96 or more, below passive): reported as warning, not degraded.
TEST(FdcanPort, ErrorWarningIsReportedAndIsNotDegraded) {
  FakeController c;
  Collect to;
  c.regs.ECR = 100u;  // TEC 100: warning, below 128
  c.regs.PSR = fdcan::kPsrEw;
  c.port.poll(0, 1024, to);
  EXPECT_EQ(c.port.controller().state(), can::ControllerState::warning);
  EXPECT_FALSE(c.port.degraded());
  EXPECT_EQ(c.port.controller().counters().tx_error_counter, 100);
}

TEST(FdcanPort, BusStateReachesTheControllerMonitor) {
  FakeController c;
  Collect to;
  c.regs.ECR = 130u;  // TEC above 127
  c.regs.PSR = fdcan::kPsrEw | fdcan::kPsrEp;
  c.port.poll(0, 1024, to);
  EXPECT_EQ(c.port.controller().state(), can::ControllerState::passive);
  EXPECT_TRUE(c.port.degraded());
  EXPECT_EQ(c.port.controller().counters().tx_error_counter, 130);

  // Bus-off: reported, and the recovery is started by leaving INIT.
  c.regs.PSR = fdcan::kPsrBo | fdcan::kPsrEp | fdcan::kPsrEw;
  c.regs.CCCR = fdcan::kCccrInit;
  c.port.poll(0, 1024, to);
  EXPECT_EQ(c.port.controller().state(), can::ControllerState::bus_off);
  EXPECT_EQ(c.regs.CCCR & fdcan::kCccrInit, 0u);
  EXPECT_EQ(c.port.counters().restarts, 1u);

  // Recovered: restarted, then active once the counters are low again.
  c.regs.PSR = 0;
  c.regs.ECR = 0;
  c.port.poll(0, 1024, to);
  EXPECT_EQ(c.port.controller().state(), can::ControllerState::active);
  EXPECT_FALSE(c.port.degraded());
  EXPECT_EQ(c.port.controller().counters().restarts, 1u);

  // A bus-off and its recovery between two ticks, seen only by the interrupt, still counts.
  c.regs.PSR = fdcan::kPsrBo;
  c.regs.IR = fdcan::kIrBo;
  c.port.on_interrupt();
  c.regs.PSR = 0;
  c.port.poll(0, 1024, to);
  EXPECT_EQ(c.port.controller().counters().bus_off_events, 2u);
  EXPECT_EQ(c.port.controller().state(), can::ControllerState::active);
}

}  // namespace
