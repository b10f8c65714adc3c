// A board port: the monitor on an STM32H743 (e.g. a NUCLEO-H743ZI) with FDCAN1 on PD0 (RX) and PD1
// (TX), 500 kbit/s, behind an external CAN transceiver. Everything board-specific is in this one
// file: the peripheral addresses, the clocks, the pins, the bit timing, the interrupt hookup and
// the 200 Hz SysTick; the driver (FdcanPort), the tick clock (SysTickClock), the start-up checks
// (start_monitor) and the loop body (monitor::MonitorLoop) are the image's.
//
// A skeleton, built with the rest of the Cortex-M7 image so that it always compiles and links
// (without heap), but not run: qemu models no FDCAN. Before a first flash: link it with the
// STM32H743's own memory map (flash at 0x08000000, DTCM at 0x20000000, AXI SRAM at 0x24000000)
// instead of the MPS2 one, and check the clock tree against the board (it is left at the reset
// state here: the core on HSI at 64 MHz, the FDCAN kernel clock from HSE at 8 MHz, the ST-LINK's
// MCO on the Nucleo, in bypass).
#include <cstdint>

#include "derail/m7/fdcan.hpp"
#include "derail/m7/fdcan_port.hpp"
#include "derail/m7/monitor_start.hpp"
#include "derail/m7/startup.hpp"
#include "derail/m7/systick_clock.hpp"
#include "derail/monitor/monitor_loop.hpp"
#include "derail/monitor/output_frames.hpp"

using namespace derail;

namespace {

// --- The board: addresses (RM0433) -----------------------------------------------------------
constexpr std::uint32_t kFdcan1Base = 0x4000A000u;
constexpr std::uint32_t kMessageRamBase = 0x4000AC00u;  // SRAMCAN, 10 KiB shared by FDCAN1 and FDCAN2
constexpr int kFdcan1It0Irq = 19;                       // FDCAN1_IT0, interrupt line 0
constexpr std::uint32_t kCoreHz = 64'000'000;           // HSI after reset

constexpr std::uint32_t kRccBase = 0x58024400u;
constexpr std::uint32_t kRccCr = 0x000, kRccD2ccip1r = 0x050, kRccAhb4enr = 0x0E0, kRccApb1henr = 0x0EC;
constexpr std::uint32_t kGpioDBase = 0x58020C00u;
constexpr std::uint32_t kGpioModer = 0x00, kGpioAfrl = 0x20;

volatile std::uint32_t& reg(std::uint32_t base, std::uint32_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(base + offset);
}

void enable_clocks_and_pins() {
  // HSE in bypass (8 MHz from the ST-LINK), then the FDCAN kernel clock from it (FDCANSEL = 00).
  reg(kRccBase, kRccCr) = reg(kRccBase, kRccCr) | (1u << 18) | (1u << 16);  // HSEBYP, HSEON
  while ((reg(kRccBase, kRccCr) & (1u << 17)) == 0) {                       // HSERDY
  }
  reg(kRccBase, kRccD2ccip1r) = reg(kRccBase, kRccD2ccip1r) & ~(3u << 28);
  reg(kRccBase, kRccAhb4enr) = reg(kRccBase, kRccAhb4enr) | (1u << 3);    // GPIODEN
  reg(kRccBase, kRccApb1henr) = reg(kRccBase, kRccApb1henr) | (1u << 8);  // FDCANEN
  // PD0, PD1: alternate function 9 (FDCAN1_RX, FDCAN1_TX).
  reg(kGpioDBase, kGpioModer) = (reg(kGpioDBase, kGpioModer) & ~0xFu) | 0xAu;
  reg(kGpioDBase, kGpioAfrl) = (reg(kGpioDBase, kGpioAfrl) & ~0xFFu) | 0x99u;
}

m7::fdcan::Registers& fdcan1() { return *reinterpret_cast<m7::fdcan::Registers*>(kFdcan1Base); }

// 500 kbit/s from the 8 MHz kernel clock: prescaler 1, 16 time quanta per bit (sync + 13 + 2: the
// sample point at 87.5 %), resynchronisation jump width 2.
void enter_init_and_set_bit_timing() {
  m7::fdcan::Registers& r = fdcan1();
  r.CCCR = r.CCCR | m7::fdcan::kCccrInit;
  while ((r.CCCR & m7::fdcan::kCccrInit) == 0) {}
  r.CCCR = r.CCCR | m7::fdcan::kCccrCce;
  constexpr std::uint32_t sjw = 2, brp = 1, tseg1 = 13, tseg2 = 2;
  r.NBTP = ((sjw - 1) << 25) | ((brp - 1) << 16) | ((tseg1 - 1) << 8) | (tseg2 - 1);
}

// --- The image on this board -------------------------------------------------------------------
m7::SysTickClock tick_clock(kCoreHz);
std::int64_t receive_time() { return tick_clock.now_ns(); }
m7::FdcanPort can_port(fdcan1(), reinterpret_cast<volatile std::uint32_t*>(kMessageRamBase), m7::FdcanLayout{},
                       &receive_time);
m7::MonitorStart start;

void fdcan1_it0_handler() { can_port.on_interrupt(); }

void enable_interrupt(int irq) {
  volatile std::uint32_t* iser = reinterpret_cast<volatile std::uint32_t*>(0xE000E100u);
  iser[irq / 32] = 1u << (irq % 32);
}

}  // namespace

extern "C" void SysTick_Handler() { tick_clock.on_interrupt(); }

extern "C" int program_main() {
  enable_clocks_and_pins();
  enter_init_and_set_bit_timing();
  m7::install_interrupt_handler(kFdcan1It0Irq, &fdcan1_it0_handler);
  can_port.start();
  enable_interrupt(kFdcan1It0Irq);

  // The built-in configuration and the built-in vehicle's map, checked before the first tick.
  m7::start_monitor(nullptr, 0, "built-in", nullptr, 0, "built-in", start);
  if (start.core == nullptr) {
    // Say why on the bus, then stop: a monitor must not tick on a map it does not trust.
    monitor::TickFrames fault;
    fault.frame[0] = monitor::start_up_fault_frame(start.fault);
    fault.count = 1;
    can_port.send(fault, monitor::TickContext{});
    for (;;) asm volatile("wfi");
  }
  tick_clock.start();
  monitor::MonitorLoop loop(*start.core, tick_clock,
                            monitor::MonitorLoopPorts{&can_port, nullptr, {&can_port, nullptr}});
  while (loop.step()) {}
  return 0;
}
