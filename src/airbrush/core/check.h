// Invariants stated in code. AIRBRUSH_DCHECK(condition) states a precondition or an invariant that only a
// bug in airbrush can break (bad input is an Error, never a failed check). It is checked where
// AIRBRUSH_DEBUG_CHECKS is defined (Debug builds and the sanitizer build that scripts/test runs) and
// compiles to nothing otherwise, so the hot loops of a release build pay nothing for it. A failed check
// prints the condition with its file and line and aborts.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace airbrush::detail {

[[noreturn]] inline void check_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "airbrush: internal check failed: %s (%s:%d)\n", condition, file, line);
  std::abort();
}

}  // namespace airbrush::detail

#ifdef AIRBRUSH_DEBUG_CHECKS
#define AIRBRUSH_DCHECK(condition) \
  ((condition) ? void(0) : ::airbrush::detail::check_failed(#condition, __FILE__, __LINE__))
#else
#define AIRBRUSH_DCHECK(condition) void(0)
#endif
