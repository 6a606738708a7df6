// Parallel loops and sorts. Every parallel pass in airbrush goes through these, so one switch decides how
// they run: on oneTBB normally, and on plain std::threads in ThreadSanitizer builds. Debian's oneTBB is not
// built with TSan, so TSan cannot see its task hand-offs and would report every pass that reads what the
// spawning thread wrote; thread creation and joining it does see, so with std::threads it checks the passes
// themselves.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#if defined(__SANITIZE_THREAD__)
#define AIRBRUSH_PLAIN_THREADS 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define AIRBRUSH_PLAIN_THREADS 1
#endif
#endif

namespace airbrush {

#ifdef AIRBRUSH_PLAIN_THREADS
namespace parallel_detail {
// Four threads whatever the core count, so that even a 2-core machine interleaves the passes.
inline constexpr std::size_t kThreads = 4;

/// Calls chunk(c) for c in [0, chunks) on that many threads and rethrows the first exception.
template <class Chunk>
void run_chunks(std::size_t chunks, Chunk&& chunk) {
  std::vector<std::exception_ptr> errors(chunks);
  auto guarded = [&](std::size_t c) {
    try {
      chunk(c);
    } catch (...) {
      errors[c] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t c = 1; c < chunks; ++c) threads.emplace_back(guarded, c);
  if (chunks) guarded(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}
}  // namespace parallel_detail
#endif

/// How many threads a parallel pass may use (at least 1).
inline int parallel_thread_count() {
#ifdef AIRBRUSH_PLAIN_THREADS
  return int(parallel_detail::kThreads);
#else
  return std::max(1, tbb::this_task_arena::max_concurrency());
#endif
}

/// Calls fn(lo, hi) on disjoint sub-ranges that together cover [begin, end), each about `grain` long or more,
/// in parallel; returns when all calls have. An exception from fn is rethrown here.
template <class Index, class Fn>
void parallel_for_ranges(Index begin, Index end, std::size_t grain, Fn&& fn) {
  if (!(begin < end)) return;
#ifdef AIRBRUSH_PLAIN_THREADS
  const std::size_t n = std::size_t(end - begin);
  const std::size_t chunks = std::min(parallel_detail::kThreads, n);
  parallel_detail::run_chunks(chunks, [&](std::size_t c) {
    const Index lo = Index(begin + Index(n * c / chunks)), hi = Index(begin + Index(n * (c + 1) / chunks));
    if (lo < hi) fn(lo, hi);
  });
  (void)grain;
#else
  tbb::parallel_for(tbb::blocked_range<Index>(begin, end, std::max<std::size_t>(1, grain)),
                    [&](const tbb::blocked_range<Index>& r) { fn(r.begin(), r.end()); });
#endif
}

/// Calls fn(i) for every i in [begin, end), in parallel; returns when all calls have.
template <class Index, class Fn>
void parallel_for(Index begin, Index end, Fn&& fn) {
#ifdef AIRBRUSH_PLAIN_THREADS
  parallel_for_ranges(begin, end, 1, [&](Index lo, Index hi) {
    for (Index i = lo; i < hi; ++i) fn(i);
  });
#else
  tbb::parallel_for(begin, end, fn);
#endif
}

/// Sorts [first, last) by `less`, in parallel (not stable: give `less` a tie-break where order matters).
template <class It, class Less = std::less<>>
void parallel_sort(It first, It last, Less less = {}) {
#ifdef AIRBRUSH_PLAIN_THREADS
  std::sort(first, last, less);  // the comparators are pure: nothing of ours runs concurrently in a sort
#else
  tbb::parallel_sort(first, last, less);
#endif
}

/// Calls fn(i) for every i in [0, n): in increasing order on this thread when `serial`, else in parallel.
/// For the passes that must give the same result either way (each task owns its own output).
template <class Fn>
void for_each_task(std::size_t n, bool serial, Fn&& fn) {
  if (serial) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
  } else {
    parallel_for(std::size_t{0}, n, fn);
  }
}

}  // namespace airbrush
