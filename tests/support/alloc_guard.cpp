#include "support/alloc_guard.hpp"

#include <cstddef>
#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
thread_local int guard_depth = 0;
thread_local std::size_t allocation_count = 0;
thread_local std::size_t allocated_bytes = 0;
inline void note(std::size_t bytes) {
  if (guard_depth > 0) {
    ++allocation_count;
    allocated_bytes += bytes;
  }
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  note(n);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  note(n * s);
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  note(n);
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
void* aligned_alloc(std::size_t a, std::size_t n) {
  note(n);
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) {
  note(n);
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note(n);
  void* p = __libc_memalign(a, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}

namespace derail::test {
AllocGuard::AllocGuard() : start_(allocation_count), start_bytes_(allocated_bytes) { ++guard_depth; }
AllocGuard::~AllocGuard() { --guard_depth; }
std::size_t AllocGuard::allocations() const { return allocation_count - start_; }
std::size_t AllocGuard::bytes() const { return allocated_bytes - start_bytes_; }
}  // namespace derail::test
