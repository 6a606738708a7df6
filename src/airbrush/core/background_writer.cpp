#include "airbrush/core/background_writer.h"

#include <algorithm>
#include <utility>

#include "airbrush/core/thread_priority.h"

namespace airbrush {

BackgroundWriter::BackgroundWriter(std::size_t waiting, bool in_turn)
    : waiting_(std::max<std::size_t>(waiting, 1)), in_turn_(in_turn), thread_([this] { run(); }) {}

BackgroundWriter::~BackgroundWriter() {
  {
    std::unique_lock lock(mutex_);
    drain(lock);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void BackgroundWriter::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

void BackgroundWriter::run_oldest(std::unique_lock<std::mutex>& lock) {
  std::function<void()> write = std::move(queue_.front());
  queue_.pop_front();
  ++running_;
  lock.unlock();
  std::exception_ptr failed;
  try {
    write();
  } catch (...) {
    failed = std::current_exception();
  }
  lock.lock();
  --running_;
  if (failed && !error_) error_ = failed;
  changed_.notify_all();
}

void BackgroundWriter::push(std::function<void()> write) {
  std::unique_lock lock(mutex_);
  rethrow_locked();
  // Full: the writer is behind (or starved); the oldest waiting write is done here rather than waited for
  // (in turn, waited for).
  if (in_turn_)
    changed_.wait(lock, [&] { return queue_.size() < waiting_ || error_; });
  else if (queue_.size() >= waiting_)
    run_oldest(lock);
  rethrow_locked();
  queue_.push_back(std::move(write));
  lock.unlock();
  changed_.notify_all();
}

void BackgroundWriter::drain(std::unique_lock<std::mutex>& lock) {
  if (in_turn_)
    changed_.wait(lock, [&] { return queue_.empty() || error_; });
  else
    while (!queue_.empty() && !error_) run_oldest(lock);
  changed_.wait(lock, [&] { return running_ == 0; });
  // After an error the rest of the queue is dropped: the files after a failed one are not written.
  queue_.clear();
}

void BackgroundWriter::finish() {
  std::unique_lock lock(mutex_);
  drain(lock);
  rethrow_locked();
}

void BackgroundWriter::run() {
  // Idle where the caller never waits on it; in turn, where it does, low (a tenth of a core's share at
  // least, so never starved).
  if (in_turn_)
    lower_this_thread_to_low();
  else
    lower_this_thread_to_idle();
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, and nothing left
    if (error_) {                // nothing after a failed write
      queue_.clear();
      continue;
    }
    run_oldest(lock);
  }
}

}  // namespace airbrush
