// GifPalette: 256 colors chosen for a video's pictures (median cut over the first frame's colors, the way
// gifsicle and FFmpeg's palettegen do), and each frame mapped to them with a light ordered dither. Written
// here, not taken from libavfilter's palettegen/paletteuse, because those need a filter graph around the
// encoder for what is a hundred lines on the frames we already hold.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace airbrush {

class GifPalette {
 public:
  /// The palette of `rgba` (width x height, 8-bit sRGB, alpha ignored): up to 256 colors.
  GifPalette(const std::uint8_t* rgba, int width, int height);

  /// The palette as FFmpeg's PAL8 frames hold it: 0xAARRGGBB, opaque; unused entries black.
  const std::array<std::uint32_t, 256>& argb() const { return argb_; }
  int size() const { return size_; }

  /// Each pixel of `rgba` as its palette index into `out` (a row `stride` bytes apart), ordered-dithered.
  void map(const std::uint8_t* rgba, int width, int height, std::uint8_t* out, int stride) const;

 private:
  std::array<std::uint32_t, 256> argb_{};
  int size_ = 0;
  std::vector<std::uint8_t> nearest_;  ///< per 5-5-5 color, the nearest palette entry
};

}  // namespace airbrush
