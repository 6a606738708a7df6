#include "recording.h"

#include <cstdio>
#include <filesystem>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "airbrush/core/frame_path.h"
#include "airbrush/image/image_io.h"
#include "airbrush/video/video_file.h"

namespace airbrush::studio {
namespace {

namespace fs = std::filesystem;

// Thrown inside the recording to stop it (the video's temporary file is removed on the way out).
struct Stopped {};

}  // namespace

TurntableRecording::TurntableRecording(std::shared_ptr<const MeshData> mesh, Look look,
                                       PortraitRequest request, std::optional<SphereMap> map,
                                       std::string path, int frames, int fps)
    : mesh_(std::move(mesh)),
      look_(std::move(look)),
      request_(std::move(request)),
      map_(std::move(map)),
      path_(std::move(path)),
      frames_(frames),
      fps_(fps) {
  if (frames_ < 1 || frames_ > 100000) throw Error(path_, "a turntable has 1 to 100000 frames");
  VideoSettings settings;
  settings.fps = fps_;
  if (is_video_path(path_))
    check_video_output(path_, request_.width, request_.height, settings);
  else if (fs::path(path_).extension() != ".png")
    throw Error(path_, "a turntable is recorded as .mp4, .webm, .gif or numbered .png frames");
  thread_ = std::thread([this] { record(); });
}

TurntableRecording::~TurntableRecording() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::string TurntableRecording::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

void TurntableRecording::record() {
  try {
    PortraitRenderer portrait;  // a headless context of its own, on this thread
    const GivenMap given = map_ ? GivenMap(*map_, 1) : GivenMap();
    Image frame;
    const auto render = [&](int i) {
      if (stop_) throw Stopped{};
      PortraitRequest r = request_;
      r.turntable_degrees = 360.0f * static_cast<float>(i) / static_cast<float>(frames_);
      r.turntable = true;
      r.sequence_frame = i;
      portrait.render_into(mesh_, look_, r, frame, given);
    };
    if (is_video_path(path_)) {
      replace_file_atomically(path_, [&](const std::string& temp) {
        VideoSettings settings;
        settings.fps = fps_;
        VideoWriter video(temp, path_, request_.width, request_.height, settings);
        for (int i = 0; i < frames_; ++i, ++done_) render(i), video.add(frame);
        video.finish();
      });
    } else {
      for (int i = 0; i < frames_; ++i, ++done_) render(i), write_image(frame, frame_path(path_, i));
    }
  } catch (const Stopped&) {
    std::lock_guard lock(error_mutex_);
    error_ = path_ + ": recording stopped";
  } catch (const std::exception& e) {
    std::lock_guard lock(error_mutex_);
    error_ = e.what();
  }
  finished_ = true;
}

}  // namespace airbrush::studio
