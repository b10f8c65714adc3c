#pragma once
// What the start-up code (startup/cortex_m7_startup.cpp) gives a program: its entry point, the
// stack's high-water mark (the stack is painted before anything runs on it), the image's layout
// from the linker script, and a RAM vector table for a board's interrupt handlers.
#include <cstddef>
#include <cstdint>

extern "C" int program_main();  // each program's entry (ISO C++ forbids calling main)
// The fault exit (weak: a board port defines its own safe state).
extern "C" [[noreturn]] void Fault_Handler();

namespace derail::m7 {

// The word the unused stack holds.
inline constexpr std::uint32_t kStackPaint = 0x57AC57ACu;

// Bytes of the stack ever written since start-up: from its top down to the deepest word that no
// longer holds the paint. Equal to stack_size_bytes() when the stack was used up.
std::size_t stack_high_water_bytes();
std::size_t stack_size_bytes();

// The image's layout, from the linker script's symbols.
struct ImageLayout {
  std::size_t flash_bytes;  // code, constant data and the .data load image
  std::size_t data_bytes;   // initialised RAM
  std::size_t bss_bytes;    // zeroed RAM
  std::size_t stack_bytes;  // reserved for the stack
};
ImageLayout image_layout();

// Cortex-M external interrupts a RAM vector table has room for (STM32H7: 150).
inline constexpr int kMaxExternalInterrupts = 160;
// Puts `handler` on external interrupt `irq` (0-based, as the NVIC numbers them): on first use
// the flash vector table is copied to RAM and VTOR points there. False if irq is out of range.
bool install_interrupt_handler(int irq, void (*handler)());

}  // namespace derail::m7
