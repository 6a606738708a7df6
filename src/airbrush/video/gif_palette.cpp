#include "airbrush/video/gif_palette.h"

#include <algorithm>
#include <limits>

namespace airbrush {
namespace {

constexpr int kBins = 32 * 32 * 32;  // colors at 5 bits a channel

int bin_of(int r, int g, int b) {
  return (r >> 3) << 10 | (g >> 3) << 5 | (b >> 3);
}
int channel_of(int bin, int c) {  // a bin's centre, 0..255, channel c (0 r, 1 g, 2 b)
  return ((bin >> (10 - 5 * c)) & 31) * 8 + 4;
}

// A box of the color cube: the bins it holds, and how many pixels they count.
struct Box {
  std::vector<int> bins;
  long long pixels = 0;
  int longest = 0;  ///< the channel it spans most
  int span = 0;     ///< and by how much
};

void measure(Box& box, const std::vector<long long>& count) {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  box.pixels = 0;
  for (int bin : box.bins) {
    box.pixels += count[std::size_t(bin)];
    for (int c = 0; c < 3; ++c)
      lo[c] = std::min(lo[c], channel_of(bin, c)), hi[c] = std::max(hi[c], channel_of(bin, c));
  }
  box.longest = 0, box.span = -1;
  for (int c = 0; c < 3; ++c)
    if (hi[c] - lo[c] > box.span) box.span = hi[c] - lo[c], box.longest = c;
}

// A 4x4 Bayer matrix, in steps of a sixteenth of a bin (8 levels of 255).
constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

}  // namespace

GifPalette::GifPalette(const std::uint8_t* rgba, int width, int height) {
  std::vector<long long> count(kBins, 0);
  for (std::size_t i = 0; i < std::size_t(width) * std::size_t(height); ++i)
    ++count[std::size_t(bin_of(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]))];
  std::vector<Box> boxes(1);
  for (int bin = 0; bin < kBins; ++bin)
    if (count[std::size_t(bin)] > 0) boxes[0].bins.push_back(bin);
  measure(boxes[0], count);
  // Median cut: split the box that holds the most pixels times its span, at its median along its longest
  // channel, until there are 256 or none can be split.
  while (boxes.size() < 256) {
    std::size_t pick = boxes.size();
    double best = 0.0;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const double score = double(boxes[k].pixels) * double(boxes[k].span);
      if (boxes[k].bins.size() > 1 && score > best) best = score, pick = k;
    }
    if (pick == boxes.size()) break;
    Box& box = boxes[pick];
    const int c = box.longest;
    std::sort(box.bins.begin(), box.bins.end(),
              [&](int a, int b) { return channel_of(a, c) < channel_of(b, c); });
    long long half = 0;
    std::size_t cut = 0;
    while (cut + 1 < box.bins.size() && 2 * (half + count[std::size_t(box.bins[cut])]) <= box.pixels)
      half += count[std::size_t(box.bins[cut++])];
    cut = std::max<std::size_t>(cut, 1);
    Box other;
    other.bins.assign(box.bins.begin() + std::ptrdiff_t(cut), box.bins.end());
    box.bins.resize(cut);
    measure(box, count);
    measure(other, count);
    boxes.push_back(std::move(other));
  }
  // Each box's color: the mean of its pixels.
  std::vector<std::array<int, 3>> colors;
  for (const Box& box : boxes) {
    if (box.pixels == 0) continue;
    double sum[3] = {0, 0, 0};
    for (int bin : box.bins)
      for (int c = 0; c < 3; ++c) sum[c] += double(count[std::size_t(bin)]) * channel_of(bin, c);
    std::array<int, 3> mean{};
    for (int c = 0; c < 3; ++c) mean[c] = std::clamp(int(sum[c] / double(box.pixels) + 0.5), 0, 255);
    colors.push_back(mean);
  }
  if (colors.empty()) colors.push_back({0, 0, 0});
  size_ = static_cast<int>(colors.size());
  for (int k = 0; k < size_; ++k)
    argb_[std::size_t(k)] = 0xFF000000u | std::uint32_t(colors[std::size_t(k)][0]) << 16 |
                            std::uint32_t(colors[std::size_t(k)][1]) << 8 |
                            std::uint32_t(colors[std::size_t(k)][2]);
  // The nearest entry of every 5-5-5 color.
  nearest_.resize(kBins);
  for (int bin = 0; bin < kBins; ++bin) {
    int best = 0, best_d = std::numeric_limits<int>::max();
    for (int k = 0; k < size_; ++k) {
      int d = 0;
      for (int c = 0; c < 3; ++c) {
        const int e = channel_of(bin, c) - colors[std::size_t(k)][std::size_t(c)];
        d += e * e;
      }
      if (d < best_d) best_d = d, best = k;
    }
    nearest_[std::size_t(bin)] = static_cast<std::uint8_t>(best);
  }
}

void GifPalette::map(const std::uint8_t* rgba, int width, int height, std::uint8_t* out, int stride) const {
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = rgba + 4 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
      const int d = kBayer[y & 3][x & 3] / 2 - 4;  // -4 .. +3: half a bin either way
      const auto dithered = [&](int v) { return std::clamp(v + d, 0, 255); };
      out[std::size_t(y) * std::size_t(stride) + std::size_t(x)] =
          nearest_[std::size_t(bin_of(dithered(p[0]), dithered(p[1]), dithered(p[2])))];
    }
}

}  // namespace airbrush
