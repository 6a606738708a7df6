// HeadlessGl: an OpenGL 4.5 (or 3.3) core context with no window, through EGL.
#pragma once

#include <memory>
#include <mutex>
#include <string>

namespace airbrush {

class HeadlessGl {
 public:
  /// Creates a context and makes it current on this thread (thread-safe; contexts share their display). Tries
  /// the EGL device platform (hardware devices first: the one to use on NVIDIA), then Mesa's surfaceless
  /// platform. AIRBRUSH_EGL=device|surfaceless forces one. Throws Error (internal) naming what failed when no
  /// context can be made.
  static std::unique_ptr<HeadlessGl> create();
  ~HeadlessGl();
  HeadlessGl(const HeadlessGl&) = delete;
  HeadlessGl& operator=(const HeadlessGl&) = delete;

  /// "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6", for logs.
  std::string description() const;
  /// Whether the context is Mesa's software rasterizer (llvmpipe or softpipe), which spreads each frame over
  /// all cores itself.
  bool software() const { return software_; }
  /// Makes the context current on the calling thread (nothing to do if it is). A context is current on one
  /// thread at a time: throws Error (internal) if it is current on another.
  void make_current() const;
  /// Makes the context no longer current on the calling thread, if it is, so another thread may use it.
  void release_current() const;

 private:
  HeadlessGl() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_;
  bool software_ = false;
};

/// Mesa's software rasterizers (llvmpipe 22.3 on Debian 12) can crash when contexts on several threads draw
/// at once: tests/python/test_threads.py's four renderers drawing in parallel crashed inside swrast_dri.so in
/// about one run in three, with LP_NUM_THREADS=1 too. So software contexts take turns across the process
/// (a software rasterizer spreads each frame over all cores itself): whoever uses, makes or destroys one on
/// a thread that others may draw from holds this. GPU contexts draw in parallel.
std::mutex& software_gl_turns();

/// `gl` current on the calling thread for a scope and released after it, so that the next use may come from
/// any thread (a context is current on one thread at a time); holding software_gl_turns() meanwhile where
/// `gl` is software.
class ContextOnThisThread {
 public:
  explicit ContextOnThisThread(const HeadlessGl& gl);
  ~ContextOnThisThread();  // released, then the turn passed on
  ContextOnThisThread(const ContextOnThisThread&) = delete;
  ContextOnThisThread& operator=(const ContextOnThisThread&) = delete;

 private:
  const HeadlessGl& gl_;
  std::unique_lock<std::mutex> turn_;
};

}  // namespace airbrush
