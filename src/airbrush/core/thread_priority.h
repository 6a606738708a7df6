// thread_priority: the calling thread's own scheduling priority lowered, for the threads that work beside a
// software rasterizer's (whose passes end together, so that one of its threads preempted holds all of them
// up). An unprivileged thread may lower its own priority but never raise it again: only threads made for
// the purpose are lowered. Where the system does not allow it, nothing changes.
#pragma once

namespace airbrush {

/// The calling thread alone to nice 10 (Linux): it runs where the normal threads leave a core, and still
/// gets about a tenth of a core where they do not, so it ends on a busy machine.
void lower_this_thread_to_low();
/// The calling thread alone to idle priority (Linux's SCHED_IDLE): it runs only where nothing else would.
/// For work the caller never waits on.
void lower_this_thread_to_idle();

}  // namespace airbrush
