#pragma once
// The process's memory as the kernel counts it (/proc/<pid>/status: VmRSS, RssAnon, VmHWM, in kB),
// read with open/read into a stack buffer so that a reading inside a no-allocation scope does not
// allocate itself (fopen and iostreams would).
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace derail::test {

struct ProcessMemory {
  bool ok = false;
  std::int64_t vm_rss_kB = 0;    // resident: anonymous + file-backed + shared
  std::int64_t rss_anon_kB = 0;  // resident anonymous (heap, stacks): what a leak makes grow
  std::int64_t vm_hwm_kB = 0;    // peak resident
};

namespace detail {
// The number after "Key:" in a status text, in kB; -1 if the key is not there.
inline std::int64_t status_field_kB(const char* text, const char* key) {
  const char* p = std::strstr(text, key);
  if (p == nullptr) return -1;
  return std::strtoll(p + std::strlen(key), nullptr, 10);
}
}  // namespace detail

// pid 0: this process.
inline ProcessMemory read_process_memory(long pid = 0) {
  std::array<char, 64> path{};
  if (pid == 0)
    std::strcpy(path.data(), "/proc/self/status");
  else {
    // Digits by hand: snprintf may allocate for locales on some libcs.
    std::array<char, 24> digits{};
    int n = 0;
    for (long v = pid; v > 0 && n < 23; v /= 10) digits[static_cast<unsigned>(n++)] = static_cast<char>('0' + v % 10);
    std::strcpy(path.data(), "/proc/");
    std::size_t at = std::strlen(path.data());
    while (n > 0) path[at++] = digits[static_cast<unsigned>(--n)];
    std::strcpy(path.data() + at, "/status");
  }
  ProcessMemory m;
  const int fd = ::open(path.data(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return m;
  std::array<char, 8192> text{};
  std::size_t used = 0;
  for (;;) {
    const ssize_t r = ::read(fd, text.data() + used, text.size() - 1 - used);
    if (r <= 0) break;
    used += static_cast<std::size_t>(r);
    if (used >= text.size() - 1) break;
  }
  ::close(fd);
  m.vm_rss_kB = detail::status_field_kB(text.data(), "VmRSS:");
  m.rss_anon_kB = detail::status_field_kB(text.data(), "RssAnon:");
  m.vm_hwm_kB = detail::status_field_kB(text.data(), "VmHWM:");
  m.ok = m.vm_rss_kB >= 0 && m.rss_anon_kB >= 0 && m.vm_hwm_kB >= 0;
  return m;
}

}  // namespace derail::test
