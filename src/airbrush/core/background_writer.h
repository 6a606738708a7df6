// background_writer: files written on a thread of their own, in order, while the caller goes on. A render
// loop hands over each finished frame and renders the next while this one is encoded and written: on
// a machine without a GPU the rendering and the encoding then share the cores instead of taking turns.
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
  /// At most `waiting` writes queued behind the one being done (at least 1).
  explicit BackgroundWriter(std::size_t waiting = 2);
  /// Waits for the queued writes (their errors, if finish() was not called, are dropped: a destructor
  /// cannot throw; callers that care call finish()).
  ~BackgroundWriter();
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  /// Queues `write` to run on the writer's thread after those queued before it, waiting while `waiting`
  /// are queued. Rethrows the first error an earlier write threw (and queues nothing more after one).
  void push(std::function<void()> write);
  /// Waits until every queued write is done; rethrows the first error one threw.
  void finish();

 private:
  void run();
  void rethrow_locked();

  std::size_t waiting_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the rest is ready
};

}  // namespace airbrush
