#pragma once
// Counts heap allocations inside a guarded scope (Drake's LimitMalloc idea): the test binary that
// links alloc_guard.cpp replaces malloc/calloc/realloc/free and the aligned variants, forwarding to
// glibc's __libc_* functions, and counts every call made while a guard is alive on this thread.
// Not linked into sanitizer builds (ASan owns malloc there).
#include <cstddef>

namespace derail::test {

class AllocGuard {
 public:
  AllocGuard();
  ~AllocGuard();
  AllocGuard(const AllocGuard&) = delete;
  AllocGuard& operator=(const AllocGuard&) = delete;
  // Allocations (malloc, calloc, realloc, aligned) seen on this thread since construction.
  std::size_t allocations() const;
  // The bytes those allocations asked for (what was freed is not subtracted).
  std::size_t bytes() const;

 private:
  std::size_t start_;
  std::size_t start_bytes_;
};

}  // namespace derail::test
