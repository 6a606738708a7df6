// TurntableRecording: the viewport's view recorded as a turntable (a video or numbered PNGs), rendered on a
// thread of its own with a headless context of its own, so the window stays live and shows its progress.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "airbrush/look/look.h"
#include "airbrush/render/portrait.h"

namespace airbrush::studio {

class TurntableRecording {
 public:
  /// Starts recording `frames` frames around the vertical axis of `request`'s view of `mesh` in `look` (its
  /// map `map` when given, as the viewport draws it) to `path`: .mp4, .webm or .gif (one video at `fps`) or
  /// .png (PATH_0000.png ...). Throws Error for a path or size that cannot be written, before starting.
  TurntableRecording(std::shared_ptr<const MeshData> mesh, Look look, PortraitRequest request,
                     std::optional<SphereMap> map, std::string path, int frames, int fps = 24);
  /// Stops a recording still running (a video is then not written) and waits for its thread.
  ~TurntableRecording();
  TurntableRecording(const TurntableRecording&) = delete;
  TurntableRecording& operator=(const TurntableRecording&) = delete;

  int frames() const { return frames_; }
  int done() const { return done_.load(); }  ///< frames rendered so far
  bool finished() const { return finished_.load(); }
  const std::string& path() const { return path_; }
  /// The error that ended it ("" when it ended well), once finished.
  std::string error() const;

 private:
  void record();

  std::shared_ptr<const MeshData> mesh_;
  Look look_;
  PortraitRequest request_;
  std::optional<SphereMap> map_;
  std::string path_;
  int frames_, fps_;
  std::atomic<int> done_{0};
  std::atomic<bool> stop_{false}, finished_{false};
  mutable std::mutex error_mutex_;
  std::string error_;
  std::thread thread_;  ///< last: started once everything above is set
};

}  // namespace airbrush::studio
