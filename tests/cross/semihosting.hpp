#pragma once
// Arm semihosting (the debugger/emulator services behind `bkpt 0xab` on M-profile): write a string
// to the host's console and exit with a status. qemu-system-arm provides it with -semihosting.
#include <cstdint>

namespace derail::cross::semihosting {

inline std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write(const char* text) { call(0x04, text); }  // SYS_WRITE0: a NUL-terminated string

// SYS_EXIT_EXTENDED: ADP_Stopped_ApplicationExit (0x20026) and the exit code, which qemu turns
// into its own exit status (on AArch32 plain SYS_EXIT carries no code, only the reason).
[[noreturn]] inline void exit(int status) {
  const std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(status)};
  call(0x20, block);
  for (;;) {
  }
}

}  // namespace derail::cross::semihosting
