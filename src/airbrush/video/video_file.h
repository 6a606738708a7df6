// video_file: a sequence of frames as one video file, encoded with Debian's libavcodec and written with
// libavformat: H.264 in MP4, VP9 in WebM, or an animated GIF, chosen by the file's extension.
#pragma once

#include <memory>
#include <string>

#include "airbrush/image/image.h"

namespace airbrush {

/// Whether `path` ends in a video format airbrush writes: .mp4, .webm or .gif (any case).
bool is_video_path(const std::string& path);

struct VideoSettings {
  int fps = 24;  ///< frames per second, 1 to 240
  /// The constant rate factor, as ffmpeg's -crf (lower: better and larger): 0 to 51 for H.264, 0 to 63
  /// for VP9; -1: the format's default (H.264 20, VP9 31). GIF has none (it is 256 colors, dithered).
  int crf = -1;
};

/// Throws Error(path, reason) unless this build's libavcodec can encode `path`'s format (the H.264 encoder,
/// libx264, for .mp4; libvpx-vp9 for .webm; gif), or when `settings` do not fit it (crf out of range, or
/// given for a GIF), or `width` x `height` does not (H.264 and VP9 here are 4:2:0: even sides). Called
/// before any frame is rendered.
void check_video_output(const std::string& path, int width, int height, const VideoSettings& settings);

/// One video being written. Frames are straight-alpha linear images of the video's size, composited over
/// black where they are transparent (a video has no alpha), turned to sRGB and then to the codec's
/// pixel format (BT.709 limited range for H.264 and VP9, as players assume for HD).
class VideoWriter {
 public:
  /// Starts `path` (its container named by `format_of`, so that a temporary file name does for the path):
  /// throws Error(path, reason) as check_video_output does, or when the file cannot be made.
  VideoWriter(const std::string& path, const std::string& format_of, int width, int height,
              const VideoSettings& settings);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes the next frame. Throws Error for a frame of another size or an encoder failure.
  void add(const Image& frame);
  /// Flushes the encoder and writes the container's trailer; the file is complete after it.
  void finish();
  int frames() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace airbrush
