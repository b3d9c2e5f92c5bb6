#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "test_support/alloc_guard.h"

namespace aibo::test {
namespace {

// Keeps the compiler from removing an allocation whose result is unused.
void* volatile g_sink = nullptr;

TEST(AllocGuard, CountsOperatorNew) {
  NoAllocScope scope;
  auto p = std::make_unique<int>(3);
  g_sink = p.get();
  EXPECT_EQ(scope.allocations(), 1u);
}

TEST(AllocGuard, CountsContainerGrowth) {
  NoAllocScope scope;
  std::vector<int> v;
  for (int i = 0; i < 100; ++i) v.push_back(i);
  g_sink = v.data();
  EXPECT_GE(scope.allocations(), 1u);
}

TEST(AllocGuard, CountsMallocWhereWatched) {
  if (!alloc_guard_watches_malloc()) GTEST_SKIP() << "malloc is not replaceable in this build";
  NoAllocScope scope;
  void* p = std::malloc(16);
  g_sink = p;
  std::free(p);
  EXPECT_EQ(scope.allocations(), 1u);
}

TEST(AllocGuard, QuietCodePasses) {
  int total = 0;
  AIBO_EXPECT_NO_ALLOC(for (int i = 0; i < 10; ++i) total += i);
  EXPECT_EQ(total, 45);
}

TEST(AllocGuard, OutsideAScopeNothingIsCounted) {
  NoAllocScope outer;
  const std::size_t before = outer.allocations();
  EXPECT_EQ(before, 0u);
}

}  // namespace
}  // namespace aibo::test
