#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "airbrush/core/thread_scratch.h"

namespace airbrush {
namespace {

TEST(ThreadScratch, KeptAcrossCallsFreshWhenNestedOwnPerThread) {
  std::vector<int>* first = nullptr;
  {
    ThreadScratch<std::vector<int>> a;
    first = &a.get();
    a.get().assign(1000, 7);
    // A second lease while the first is held (a nested call on this thread) gets its own, empty object.
    ThreadScratch<std::vector<int>> nested;
    EXPECT_NE(&nested.get(), first);
    EXPECT_TRUE(nested.get().empty());
  }
  {
    ThreadScratch<std::vector<int>> again;  // the kept object, with what the last call left in it
    EXPECT_EQ(&again.get(), first);
    EXPECT_EQ(again.get().size(), 1000u);
  }
  std::vector<int>* other = nullptr;
  std::thread([&] {
    ThreadScratch<std::vector<int>> t;
    other = &t.get();
    EXPECT_TRUE(t.get().empty());
  }).join();
  EXPECT_NE(other, first);
}

}  // namespace
}  // namespace airbrush
