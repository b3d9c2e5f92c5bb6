// Runtime no-heap guard for host tests.
//
// The test binaries replace the global operator new/delete (every target) and, on the plain host
// build, malloc/calloc/realloc/free as well. While a NoAllocScope is alive every allocation is
// counted (and still served, so the test can report instead of crash). Firmware calls are wrapped
// in AIBO_EXPECT_NO_ALLOC, which fails the test when anything allocated.
#ifndef AIBO_TEST_SUPPORT_ALLOC_GUARD_H
#define AIBO_TEST_SUPPORT_ALLOC_GUARD_H

#include <gtest/gtest.h>

#include <cstddef>

namespace aibo::test {

class NoAllocScope {
 public:
  NoAllocScope();
  ~NoAllocScope();
  NoAllocScope(const NoAllocScope&) = delete;
  NoAllocScope& operator=(const NoAllocScope&) = delete;
  // Allocations counted since this scope began (nested scopes included).
  std::size_t allocations() const;

 private:
  std::size_t start_;
};

// True when the C heap (malloc) is watched as well as operator new.
bool alloc_guard_watches_malloc();

}  // namespace aibo::test

#define AIBO_EXPECT_NO_ALLOC(statement)                                                \
  do {                                                                                 \
    ::aibo::test::NoAllocScope aibo_no_alloc_scope_;                                   \
    statement;                                                                         \
    EXPECT_EQ(aibo_no_alloc_scope_.allocations(), 0u) << "heap allocation inside: " #statement; \
  } while (0)

#endif
