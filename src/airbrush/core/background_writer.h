// background_writer: files written on a thread of their own while the caller goes on. A render loop hands
// over each finished frame and renders the next while this one is encoded and written: on a machine
// without a GPU the rendering and the encoding then share the cores instead of taking turns.
//
// The writer's thread runs at idle priority (Linux's SCHED_IDLE): it takes only the time the renderer's
// threads leave, and never preempts them (a software rasterizer's threads meet at the end of each pass,
// so one preempted thread holds up all of them). It never holds the caller up either: where the queue is
// full, the caller runs the oldest waiting write itself, so a writer starved by a busy machine costs the
// caller no more than writing in turn would. A video's frames, which must reach the encoder one at a time
// and in order, are written `in_turn`: on the writer's thread alone, at low priority (nice 10: it still
// gets a tenth of a core where the machine is busy, so the caller, waiting where the queue is full, is
// never held up for good).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace airbrush {

class BackgroundWriter {
 public:
  /// At most `waiting` writes queued behind the ones being done (at least 1); `in_turn`: one at a time,
  /// in order, on the writer's thread (above).
  explicit BackgroundWriter(std::size_t waiting = 2, bool in_turn = false);
  /// Does or waits for the queued writes (their errors, if finish() was not called, are dropped: a
  /// destructor cannot throw; callers that care call finish()).
  ~BackgroundWriter();
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  /// Queues `write`. Writes start in the order pushed, on the writer's thread, or on the caller's where
  /// the queue is full (the oldest waiting one, before this returns), so two may run at once; in turn,
  /// this waits instead. Rethrows the first error an earlier write threw (and queues nothing more after
  /// one).
  void push(std::function<void()> write);
  /// Does the queued writes here (in turn: waits for them) and waits for the one the writer is doing;
  /// rethrows the first error one threw.
  void finish();

 private:
  void run();
  // Pops the oldest queued write and runs it on this thread, `lock` released meanwhile; an error is kept.
  void run_oldest(std::unique_lock<std::mutex>& lock);
  // Does (or, in turn, waits for) the queued writes and waits for those running; drops what an error left.
  void drain(std::unique_lock<std::mutex>& lock);
  void rethrow_locked();

  std::size_t waiting_;
  bool in_turn_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  int running_ = 0;  // writes being done, on either thread
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the rest is ready
};

}  // namespace airbrush
