// PassTimer: where FrameSettings::profile asks, each pass of a frame timed on the wall clock, ending with a
// glFinish so that the GL's queued work is counted in the pass that queued it. The finishes keep passes
// from overlapping, so a profiled frame takes a little longer than one that is not.
#pragma once

#include <epoxy/gl.h>

#include <chrono>

#include "airbrush/render/renderer.h"

namespace airbrush {

class PassTimer {
 public:
  /// Starts a frame: the timer runs where `on`, and records into `stats` (its passes cleared).
  void start(bool on, FrameStats& stats) {
    on_ = on, stats_ = &stats;
    stats.passes.clear();
    if (on) glFinish(), last_ = std::chrono::steady_clock::now();
  }
  /// Ends the pass `name` (a string that outlives the stats: a literal).
  void end(const char* name) {
    if (!on_) return;
    glFinish();
    const auto now = std::chrono::steady_clock::now();
    stats_->passes.push_back({name, std::chrono::duration<double, std::milli>(now - last_).count()});
    last_ = now;
  }

 private:
  bool on_ = false;
  FrameStats* stats_ = nullptr;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace airbrush
