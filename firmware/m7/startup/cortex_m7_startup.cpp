// Cortex-M7 start-up for every bare-metal program of the project: vector table, FPU on, the stack
// painted (for its high-water mark), .data copied, .bss zeroed, static constructors,
// program_main(), then semihosting exit with its status (so qemu-system-arm exits with it). Any
// fault also exits, with status 3, instead of hanging. The fault handlers are weak: on a board
// without a debugger a semihosting call stops the core, so a board port defines its own (a safe
// state, a reset).
#include <cstdint>

#include "derail/m7/semihosting.hpp"
#include "derail/m7/startup.hpp"

extern "C" {
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern std::uint32_t __stack_bottom[], __stack_top[], __flash_end[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler() __attribute__((weak));
void Default_Handler() __attribute__((weak));
void NMI_Handler() __attribute__((weak));  // a watchdog's first stage (firmware/m7/README.md)
// A board port defines what it uses; the rest take Default_Handler.
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
}

namespace {

constexpr int kSystemVectors = 16;  // initial SP, reset and the 14 system exceptions

// Everything after the FPU is enabled: the compiler may use d-registers from here on.
[[noreturn]] __attribute__((noinline)) void start_after_fpu() {
  // Paint the stack below this frame (a margin of 64 words for it), before anything else uses it.
  std::uint32_t* sp = nullptr;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (volatile std::uint32_t* p = __stack_bottom; p < sp - 64; ++p) *p = derail::m7::kStackPaint;
  for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  derail::m7::semihosting::exit(program_main());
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
  derail::m7::semihosting::write("fault: the program took a Cortex-M exception\n");
  derail::m7::semihosting::exit(3);
}

// No NMI is expected without a watchdog that raises it: a fault.
extern "C" void NMI_Handler() { Fault_Handler(); }

extern "C" void Default_Handler() {
  derail::m7::semihosting::write("fault: an interrupt without a handler\n");
  derail::m7::semihosting::exit(3);
}

// Initial stack pointer, reset, NMI, HardFault, MemManage, BusFault, UsageFault, 4 reserved,
// SVCall, DebugMonitor, reserved, PendSV, SysTick.
__attribute__((section(".isr_vector"), used)) const void* const kVectorTable[kSystemVectors] = {
    __stack_top,
    reinterpret_cast<const void*>(&Reset_Handler),
    reinterpret_cast<const void*>(&NMI_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    reinterpret_cast<const void*>(&SVC_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    nullptr,
    reinterpret_cast<const void*>(&PendSV_Handler),
    reinterpret_cast<const void*>(&SysTick_Handler),
};

namespace derail::m7 {

std::size_t stack_size_bytes() {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(__stack_bottom));
}

std::size_t stack_high_water_bytes() {
  const volatile std::uint32_t* p = __stack_bottom;
  while (p < __stack_top && *p == kStackPaint) ++p;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(__stack_top) - reinterpret_cast<std::uintptr_t>(p));
}

ImageLayout image_layout() {
  const auto at = [](const void* p) { return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(p)); };
  return ImageLayout{at(__flash_end), at(__data_end) - at(__data_start), at(__bss_end) - at(__bss_start),
                     stack_size_bytes()};
}

namespace {
// The RAM vector table: VTOR needs it aligned to its size rounded up to a power of two (176 words -> 1 KiB).
alignas(1024) const void* ram_vectors[kSystemVectors + kMaxExternalInterrupts];
bool ram_vectors_installed = false;
}  // namespace

bool install_interrupt_handler(int irq, void (*handler)()) {
  if (irq < 0 || irq >= kMaxExternalInterrupts) return false;
  if (!ram_vectors_installed) {
    for (int i = 0; i < kSystemVectors; ++i) ram_vectors[i] = kVectorTable[i];
    for (int i = kSystemVectors; i < kSystemVectors + kMaxExternalInterrupts; ++i)
      ram_vectors[i] = reinterpret_cast<const void*>(&Default_Handler);
    volatile std::uint32_t& vtor = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED08u);
    vtor = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(ram_vectors));
    asm volatile("dsb\n\tisb" ::: "memory");
    ram_vectors_installed = true;
  }
  ram_vectors[kSystemVectors + irq] = reinterpret_cast<const void*>(handler);
  asm volatile("dsb" ::: "memory");
  return true;
}

}  // namespace derail::m7
