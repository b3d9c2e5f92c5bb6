#include "test_support/alloc_guard.h"

#include <cstdlib>
#include <new>

namespace {
// Plain counters: the test binaries are single-threaded while a scope is open.
int g_depth = 0;
std::size_t g_count = 0;

inline void note() {
  if (g_depth > 0) ++g_count;
}

void* checked_malloc(std::size_t n);
}  // namespace

#if defined(AIBO_ALLOC_GUARD_MALLOC)
// glibc's own entry points, so the replacements below can forward to the real allocator.
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void __libc_free(void*);

extern "C" void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
extern "C" void free(void* p) { __libc_free(p); }

namespace {
void* checked_malloc(std::size_t n) {
  void* p = __libc_malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void raw_free(void* p) { __libc_free(p); }
}  // namespace
#else
namespace {
void* checked_malloc(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void raw_free(void* p) { std::free(p); }
}  // namespace
#endif

void* operator new(std::size_t n) {
  note();
  return checked_malloc(n);
}
void* operator new[](std::size_t n) {
  note();
  return checked_malloc(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note();
  try {
    return checked_malloc(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  note();
  try {
    return checked_malloc(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) {
  note();
  const std::size_t align = static_cast<std::size_t>(a);
  void* p = std::aligned_alloc(align, (n + align - 1) / align * align);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p) noexcept { raw_free(p); }
void operator delete[](void* p) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t) noexcept { raw_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { raw_free(p); }

namespace aibo::test {

NoAllocScope::NoAllocScope() : start_(g_count) { ++g_depth; }
NoAllocScope::~NoAllocScope() { --g_depth; }
std::size_t NoAllocScope::allocations() const { return g_count - start_; }

bool alloc_guard_watches_malloc() {
#if defined(AIBO_ALLOC_GUARD_MALLOC)
  return true;
#else
  return false;
#endif
}

}  // namespace aibo::test
