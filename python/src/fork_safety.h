// fork() and the module: what a child forked from a process that used airbrush can and cannot do.
//
// fork() copies a process's memory but not its threads. Two kinds of thread matter here: oneTBB's workers
// (the parallel passes) and the GL driver's (llvmpipe's rasterizers, a GPU driver's). Before each fork the
// module lets oneTBB's workers finish and exit, so that the child starts with none and makes its own on first
// use (and its exit does not detach threads it does not have). The GL driver's threads cannot be stopped that
// way: a child forked after OpenGL started in its parent refuses to render, with an error saying what works
// instead (multiprocessing's spawn or forkserver, or renderers made only after forking), and leaves its
// copies of the parent's contexts alone.
#pragma once

namespace airbrush::python {

/// Registers the fork handlers (once; module import calls it).
void install_fork_handlers();
/// Called as a renderer starts OpenGL.
void note_gl_started();
/// Whether this process is a child forked after OpenGL started in its parent.
bool forked_after_gl();
/// Throws Error (internal; Python's RuntimeError) naming `function` in such a child.
void check_not_forked(const char* function);

}  // namespace airbrush::python
