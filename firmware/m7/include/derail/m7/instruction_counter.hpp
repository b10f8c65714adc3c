#pragma once
// Executed instructions, counted deterministically under the emulator. With
// `qemu-system-arm -icount shift=0` qemu's virtual clock advances exactly 1 ns per executed guest
// instruction (and is read exactly at an MMIO access, which ends its translation block), and the
// MPS2 board's CMSDK APB timer 0 (0x40000000) counts down at the board's 25 MHz SYSCLK on that
// virtual clock: one count per 40 instructions. The count is therefore a function of the program,
// its input and its semihosting command line (the path qemu passes shifts the phase by 1-3
// counts): the same on every host and every run from one directory; resolution 40 instructions.
// (SysTick in qemu also runs from the 25 MHz clock but has 24 bits; the DWT cycle counter is not
// modelled by qemu.) On a real MPS2 board the same timer counts 25 MHz clock cycles instead.
#include <cstdint>

namespace derail::m7 {

class InstructionCounter {
 public:
  static constexpr std::uint32_t kInstructionsPerCount = 40;  // 1 ns per instruction, 25 MHz

  // Starts timer 0 as a free-running 32-bit down-counter.
  InstructionCounter() {
    regs().ctrl = 0;
    regs().reload = 0xFFFFFFFFu;
    regs().value = 0xFFFFFFFFu;
    regs().ctrl = 1;  // enable, PCLK, no interrupt
  }

  // The timer's count since start (wraps after 2^32 counts: 171 s of virtual time; differences of
  // two reads less than that apart are exact modulo 2^32).
  std::uint32_t counts() const { return 0xFFFFFFFFu - regs().value; }
  static std::uint64_t instructions(std::uint32_t from, std::uint32_t to) {
    return static_cast<std::uint64_t>(to - from) * kInstructionsPerCount;
  }

 private:
  struct Registers {
    volatile std::uint32_t ctrl;
    volatile std::uint32_t value;
    volatile std::uint32_t reload;
    volatile std::uint32_t intstatus;
  };
  static Registers& regs() { return *reinterpret_cast<Registers*>(0x40000000u); }
};

}  // namespace derail::m7
