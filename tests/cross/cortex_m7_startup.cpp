// Minimal Cortex-M7 start-up for the bare-metal test programs: vector table, FPU on, .data copied,
// .bss zeroed, static constructors, program_main(), then semihosting exit with its status (so
// qemu-system-arm exits with it). Any fault also exits, with status 3, instead of hanging.
#include <cstdint>

#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[], __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int program_main();  // each program's entry (ISO C++ forbids calling main)
[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
}

namespace {

// Everything after the FPU is enabled: the compiler may use d-registers from here on.
[[noreturn]] __attribute__((noinline)) void start_after_fpu() {
  for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  derail::cross::semihosting::exit(program_main());
}

}  // namespace

extern "C" [[noreturn]] void Reset_Handler() {
  // CPACR: full access to CP10/CP11 (the FPU); without it the first VFP instruction faults.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  start_after_fpu();
}

extern "C" [[noreturn]] void Fault_Handler() {
  derail::cross::semihosting::write("fault: the program took a Cortex-M exception\n");
  derail::cross::semihosting::exit(3);
}

// Initial stack pointer, reset, then NMI, HardFault, MemManage, BusFault, UsageFault.
__attribute__((section(".isr_vector"), used)) const void* const kVectorTable[8] = {
    __stack_top,
    reinterpret_cast<const void*>(&Reset_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    nullptr,
};
