#include "airbrush/core/thread_priority.h"

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace airbrush {

void lower_this_thread_to_low() {
#ifdef __linux__
  // Linux keeps a nice value per thread; PRIO_PROCESS with a thread id sets this thread's alone.
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
}

void lower_this_thread_to_idle() {
#ifdef __linux__
  sched_param none{};
  (void)pthread_setschedparam(pthread_self(), SCHED_IDLE, &none);
#endif
}

}  // namespace airbrush
