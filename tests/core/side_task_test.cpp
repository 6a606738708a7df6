// SideTask: work on a thread of its own at low priority, its result taken where it has finished, dropped
// (for the caller to do itself) where it has not within the last work's CPU time.
#include <gtest/gtest.h>

#include <atomic>
#include <ctime>
#include <stdexcept>
#include <string>
#include <thread>

#include "airbrush/core/side_task.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace airbrush {
namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// Waits (up to a minute, for a very busy machine) until the task's work has finished.
template <class T>
void wait_until_ready(const SideTask<T>& task) {
  for (int i = 0; i < 60000 && !task.ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(task.ready());
}

TEST(SideTask, AFinishedWorksResultIsTakenOnceAndItsErrorRethrown) {
  SideTask<std::string> task;
  EXPECT_FALSE(task.ready());
  EXPECT_FALSE(task.take()) << "nothing started";
  task.start([] {
#ifdef __linux__
    return std::to_string(getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid))));
#else
    return std::string("10");
#endif
  });
  wait_until_ready(task);
  const std::optional<std::string> result = task.take();
  ASSERT_TRUE(result);
  EXPECT_EQ(*result, "10") << "the work runs at nice 10";
  EXPECT_FALSE(task.take()) << "taken once";
  EXPECT_EQ(getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid))), 0)
      << "the caller's is its own";
  task.start([]() -> std::string { throw std::runtime_error("the work's own error"); });
  wait_until_ready(task);
  EXPECT_THROW(task.take(), std::runtime_error);
}

TEST(SideTask, AnUnfinishedWorkIsDroppedAndRunsOnToItsEndWhileNoOtherStarts) {
  std::atomic<bool> release{false}, ended{false};
  {
    SideTask<int> task;
    task.start([&] {
      while (!release) std::this_thread::sleep_for(std::chrono::microseconds(200));
      ended = true;
      return 1;
    });
    EXPECT_FALSE(task.take()) << "not finished, and no work has taken any time yet: dropped at once";
    // While it runs no other starts: the caller does the work itself.
    EXPECT_FALSE(task.start([] { return 3; }));
    EXPECT_FALSE(task.take());
    release = true;
    // Once the dropped work's thread has ended (a moment after its work returns), the next one starts,
    // and its result is its own, not the dropped one's.
    bool started = false;
    for (int i = 0; i < 60000 && !started; ++i) {
      started = task.start([] { return 2; });
      if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(started);
    EXPECT_TRUE(ended);
    wait_until_ready(task);
    const std::optional<int> second = task.take();
    ASSERT_TRUE(second);
    EXPECT_EQ(*second, 2);
  }
}

TEST(SideTask, TheDestructorWaitsForADroppedWork) {
  std::atomic<bool> release{false}, ended{false};
  std::thread releaser;
  {
    SideTask<int> task;
    task.start([&] {
      while (!release) std::this_thread::sleep_for(std::chrono::microseconds(200));
      ended = true;
      return 1;
    });
    EXPECT_FALSE(task.take());
    releaser = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      release = true;
    });
  }
  EXPECT_TRUE(ended);
  releaser.join();
}

TEST(SideTask, TakeWaitsAsLongAsTheLastWorkTookItsThread) {
  SideTask<int> task;
  task.start([] {  // 300 ms of its thread's time
    const double start = thread_cpu_ms();
    while (thread_cpu_ms() - start < 300.0) {
    }
    return 1;
  });
  wait_until_ready(task);
  ASSERT_EQ(task.take(), std::optional<int>(1));
  // The next work ends 20 ms after take() is called: take() waits for it.
  std::atomic<bool> release{false};
  task.start([&] {
    while (!release) std::this_thread::sleep_for(std::chrono::microseconds(200));
    return 2;
  });
  std::thread releaser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    release = true;
  });
  const std::optional<int> second = task.take();
  releaser.join();
  ASSERT_TRUE(second) << "dropped rather than waited for";
  EXPECT_EQ(*second, 2);
}

}  // namespace
}  // namespace airbrush
