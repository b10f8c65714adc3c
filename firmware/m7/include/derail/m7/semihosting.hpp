#pragma once
// Arm semihosting: the debugger's or emulator's services behind `bkpt 0xab` on M-profile
// (qemu-system-arm provides them with -semihosting): the console, files on the host, the command
// line and the exit status. Only the test and measurement programs use it (the log port, the
// golden-hash and footprint programs); a board port has no host to ask. Each call is one
// instruction for the emulator's instruction count.
#include <cstddef>
#include <cstdint>

namespace derail::m7::semihosting {

enum Op : std::uint32_t {
  kOpen = 0x01,
  kClose = 0x02,
  kWrite0 = 0x04,
  kWrite = 0x05,
  kRead = 0x06,
  kFlen = 0x0C,
  kGetCmdline = 0x15,
  kExitExtended = 0x20,
};

inline std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

// SYS_WRITE0: a NUL-terminated string on the host's console (qemu's stdout).
inline void write(const char* text) { call(kWrite0, text); }

// SYS_EXIT_EXTENDED: ADP_Stopped_ApplicationExit (0x20026) and the exit code, which qemu turns
// into its own exit status (on AArch32 plain SYS_EXIT carries no code, only the reason).
[[noreturn]] inline void exit(int status) {
  const std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(status)};
  call(kExitExtended, block);
  for (;;) {}
}

// ISO C fopen modes as SYS_OPEN numbers them.
enum class Mode : std::uint32_t { read_binary = 1, write_binary = 5 };

// A host file; -1 when it cannot be opened. `name` is NUL-terminated.
inline int open(const char* name, Mode mode) {
  std::size_t length = 0;
  while (name[length] != '\0') ++length;
  const std::uint32_t block[3] = {reinterpret_cast<std::uint32_t>(name), static_cast<std::uint32_t>(mode),
                                  static_cast<std::uint32_t>(length)};
  return static_cast<int>(call(kOpen, block));
}

inline bool close(int handle) {
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(handle)};
  return call(kClose, block) == 0;
}

// Reads up to `size` bytes: the number read (0 at the end of the file), or -1.
inline long read(int handle, void* out, std::size_t size) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), reinterpret_cast<std::uint32_t>(out),
                                  static_cast<std::uint32_t>(size)};
  const std::uint32_t not_read = call(kRead, block);
  if (not_read > size) return -1;
  return static_cast<long>(size - not_read);
}

// Writes `size` bytes; true when all were written.
inline bool write(int handle, const void* data, std::size_t size) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle), reinterpret_cast<std::uint32_t>(data),
                                  static_cast<std::uint32_t>(size)};
  return call(kWrite, block) == 0;
}

// The file's length in bytes, or -1.
inline long file_length(int handle) {
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(handle)};
  return static_cast<long>(static_cast<std::int32_t>(call(kFlen, block)));
}

// SYS_GET_CMDLINE: the command line (qemu: the kernel's file name, then -append's text) into
// `out`, NUL-terminated; false if it does not fit or there is none.
inline bool command_line(char* out, std::size_t capacity) {
  std::uint32_t block[2] = {reinterpret_cast<std::uint32_t>(out), static_cast<std::uint32_t>(capacity)};
  return call(kGetCmdline, block) == 0;
}

}  // namespace derail::m7::semihosting
