// side_task: work started on a thread of its own at low priority, for a core that the caller's other work
// leaves idle (the renderer's: while llvmpipe sets the surface pass's triangles up on the calling thread,
// one of two cores idles through most of the pass). At normal priority that thread would preempt the
// rasterizer's, whose passes end together, so that one preempted thread holds all of them up; at low
// priority it takes what they leave. It never holds the caller up for long either: where its result is
// wanted and it has not finished, the caller waits at most as long as the work last took (its own CPU
// time), then drops it and does the work itself, so a thread starved by a busy machine costs the caller no
// more than doing the work in turn would, plus that wait.
#pragma once

#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace airbrush {

namespace side_task_detail {

/// Runs `work` here at low priority (Linux: nice 10, this thread alone; a lower priority cannot be raised
/// again, so each task has a thread of its own), its parallel loops on this one core; returns the CPU time
/// it took.
std::chrono::nanoseconds run_at_low_priority(const std::function<void()>& work);

}  // namespace side_task_detail

template <class Result>
class SideTask {
 public:
  SideTask() = default;
  /// Waits for every thread it started (a dropped work's too).
  ~SideTask() {
    for (Running& r : threads_) r.thread.join();
  }
  SideTask(const SideTask&) = delete;
  SideTask& operator=(const SideTask&) = delete;

  /// Starts `work` on a thread of its own, and returns true; or, where a work dropped before is still
  /// running (the machine is busy), starts nothing and returns false, so that the caller does the work
  /// itself and threads do not pile up. The work must own what it writes and what it reads must outlive it
  /// (a dropped work runs on to its end). The result of a work started before and not taken is dropped.
  bool start(std::function<Result()> work) {
    join_finished();
    current_.reset();
    if (!threads_.empty()) return false;
    auto state = std::make_shared<State>();
    std::thread thread([state, work = std::move(work)] {
      std::optional<Result> result;
      std::exception_ptr error;
      const std::chrono::nanoseconds cpu = side_task_detail::run_at_low_priority([&] {
        try {
          result.emplace(work());
        } catch (...) {
          error = std::current_exception();
        }
      });
      std::lock_guard lock(state->mutex);
      state->result = std::move(result), state->error = error, state->cpu = cpu, state->done = true;
      state->finished.notify_all();
    });
    threads_.push_back({std::move(thread), state});
    current_ = std::move(state);
    return true;
  }

  /// Whether the work last started (and not taken) has finished.
  bool ready() const {
    if (!current_) return false;
    std::lock_guard lock(current_->mutex);
    return current_->done;
  }

  /// The result of the work last started, rethrowing what it threw, where it finishes within the CPU time
  /// the last finished work took; else none, and the work is dropped (the caller does it itself). None
  /// where nothing was started, or it was taken already.
  std::optional<Result> take() {
    const std::shared_ptr<State> state = std::move(current_);
    if (!state) return std::nullopt;
    std::unique_lock lock(state->mutex);
    state->finished.wait_for(lock, patience_, [&] { return state->done; });
    if (!state->done) return std::nullopt;
    patience_ = state->cpu;
    if (state->error) std::rethrow_exception(state->error);
    return std::move(state->result);
  }

 private:
  struct State {
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::optional<Result> result;
    std::exception_ptr error;
    std::chrono::nanoseconds cpu{0};
  };
  struct Running {
    std::thread thread;
    std::shared_ptr<State> state;
  };

  void join_finished() {
    for (auto it = threads_.begin(); it != threads_.end();) {
      bool done;
      {
        std::lock_guard lock(it->state->mutex);
        done = it->state->done;
      }
      if (!done) {
        ++it;
        continue;
      }
      it->thread.join();
      it = threads_.erase(it);
    }
  }

  std::shared_ptr<State> current_;
  std::vector<Running> threads_;
  std::chrono::nanoseconds patience_{0};  ///< the CPU time of the last work taken
};

}  // namespace airbrush
