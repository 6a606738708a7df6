// for_each_task: runs numbered tasks on all cores, or in order on this thread, for the passes that must give
// the same result either way (each task owns its own output).
#pragma once

#include <cstddef>

#include <tbb/parallel_for.h>

namespace airbrush {

/// Calls fn(i) for every i in [0, n): in increasing order on this thread when `serial`, else in parallel.
template <class Fn>
void for_each_task(std::size_t n, bool serial, Fn&& fn) {
  if (serial) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
  } else {
    tbb::parallel_for(std::size_t{0}, n, fn);
  }
}

}  // namespace airbrush
