// ThreadScratch: a per-thread object kept between calls (grown buffers, cached plans), leased for the length
// of one call. A thread waiting inside its own parallel loop may run another task; should that task start
// the same kind of call, it gets a fresh object of its own instead of the one in use.
//
// Hand the leased object to the tasks by reference: a thread_local named inside a task is the task thread's.
#pragma once

namespace airbrush {

template <class T, class Tag = T>
class ThreadScratch {
 public:
  ThreadScratch() {
    if (!busy_) busy_ = leased_ = true;
  }
  ~ThreadScratch() {
    if (leased_) busy_ = false;
  }
  ThreadScratch(const ThreadScratch&) = delete;
  ThreadScratch& operator=(const ThreadScratch&) = delete;

  /// The thread's kept object, or a fresh one when that is in use further up this thread's stack.
  T& get() { return leased_ ? kept_ : own_; }

 private:
  static inline thread_local T kept_{};
  static inline thread_local bool busy_ = false;
  bool leased_ = false;
  T own_{};
};

}  // namespace airbrush
