// thread_priority: a thread's own priority lowered, and no other thread's.
#include <gtest/gtest.h>

#include <thread>

#include "airbrush/core/thread_priority.h"

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace airbrush {
namespace {

#ifdef __linux__
int own_nice() {
  return getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
}
int own_policy() {
  int policy = -1;
  sched_param param{};
  pthread_getschedparam(pthread_self(), &policy, &param);
  return policy;
}

TEST(ThreadPriority, LowIsNiceTenAndIdleIsSchedIdleForTheCallingThreadAlone) {
  const int caller_nice = own_nice(), caller_policy = own_policy();
  int low_nice = 0, low_policy = -1, idle_policy = -1;
  std::thread([&] {
    lower_this_thread_to_low();
    low_nice = own_nice(), low_policy = own_policy();
  }).join();
  std::thread([&] {
    lower_this_thread_to_idle();
    idle_policy = own_policy();
  }).join();
  EXPECT_EQ(low_nice, caller_nice < 10 ? 10 : caller_nice);
  EXPECT_EQ(low_policy, SCHED_OTHER);
  EXPECT_EQ(idle_policy, SCHED_IDLE);
  EXPECT_EQ(own_nice(), caller_nice) << "the caller's own is unchanged";
  EXPECT_EQ(own_policy(), caller_policy);
}
#endif

}  // namespace
}  // namespace airbrush
