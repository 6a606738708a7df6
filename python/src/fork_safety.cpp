#include "fork_safety.h"

#include <pthread.h>

#include <atomic>
#include <new>

#include <tbb/global_control.h>

#include "airbrush/core/error.h"

namespace airbrush::python {
namespace {

std::atomic<bool> gl_started{false};
std::atomic<bool> forked_child_of_gl{false};

void before_fork() {
  // Waits for oneTBB's workers to exit; best effort: while another thread is inside a parallel pass it
  // returns false at once, and that child must not use airbrush's parallel passes or exit normally.
  tbb::task_scheduler_handle workers{tbb::attach{}};
  (void)tbb::finalize(workers, std::nothrow);
}

void in_child() {
  if (gl_started) forked_child_of_gl = true;
}

}  // namespace

void install_fork_handlers() {
  static const int registered = pthread_atfork(before_fork, nullptr, in_child);
  (void)registered;
}

void note_gl_started() {
  gl_started = true;
}

bool forked_after_gl() {
  return forked_child_of_gl;
}

void check_not_forked(const char* function) {
  if (forked_child_of_gl)
    throw Error(function,
                "this process was forked after OpenGL started in its parent, and OpenGL cannot run in such "
                "a child; use multiprocessing's 'spawn' or 'forkserver' start method, or make the first "
                "Renderer after forking",
                Error::Kind::internal);
}

}  // namespace airbrush::python
