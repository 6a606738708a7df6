#include "airbrush/core/side_task.h"

#include <ctime>

#include "airbrush/core/parallel.h"
#include "airbrush/core/thread_priority.h"

namespace airbrush::side_task_detail {
namespace {

std::chrono::nanoseconds thread_cpu_time() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec);
}

}  // namespace

std::chrono::nanoseconds run_at_low_priority(const std::function<void()>& work) {
  // Low rather than idle: where the machine is busy with other work, the thread still gets a tenth of a
  // core's share, so a dropped task ends.
  lower_this_thread_to_low();
  const std::chrono::nanoseconds start = thread_cpu_time();
#ifdef AIRBRUSH_PLAIN_THREADS
  work();
#else
  tbb::task_arena one(1);
  one.execute(work);
#endif
  return thread_cpu_time() - start;
}

}  // namespace airbrush::side_task_detail
