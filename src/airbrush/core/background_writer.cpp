#include "airbrush/core/background_writer.h"

#include <algorithm>
#include <utility>

namespace airbrush {

BackgroundWriter::BackgroundWriter(std::size_t waiting)
    : waiting_(std::max<std::size_t>(waiting, 1)), thread_([this] { run(); }) {}

BackgroundWriter::~BackgroundWriter() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.empty() && !busy_; });
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void BackgroundWriter::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

void BackgroundWriter::push(std::function<void()> write) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < waiting_ || error_; });
  rethrow_locked();
  queue_.push_back(std::move(write));
  lock.unlock();
  changed_.notify_all();
}

void BackgroundWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  // After an error the rest of the queue is dropped: the files after a failed one are not written.
  changed_.wait(lock, [&] { return !busy_; });
  queue_.clear();
  rethrow_locked();
}

void BackgroundWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, and nothing left
    std::function<void()> write = std::move(queue_.front());
    queue_.pop_front();
    if (error_) continue;  // nothing after a failed write
    busy_ = true;
    lock.unlock();
    std::exception_ptr failed;
    try {
      write();
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failed && !error_) error_ = failed;
    changed_.notify_all();
  }
}

}  // namespace airbrush
