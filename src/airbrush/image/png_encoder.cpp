#include "airbrush/image/png_encoder.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "airbrush/core/error.h"
#include "airbrush/image/srgb8.h"
#include "airbrush/image/zlib_runs.h"

namespace airbrush {
namespace {

constexpr std::size_t kMaxChunk = (1u << 31) - 1;  // a chunk's data at most

void append_u32(std::string& out, std::uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

// A chunk: its data's length, its type, the data, and the CRC-32 of type and data.
void append_chunk(std::string& out, const char* type, const char* data, std::size_t n) {
  append_u32(out, static_cast<std::uint32_t>(n));
  const std::size_t start = out.size();
  out.append(type, 4);
  out.append(data, n);
  append_u32(out, static_cast<std::uint32_t>(
                      crc32_z(0, reinterpret_cast<const Bytef*>(out.data() + start), out.size() - start)));
}

bool same_bits(const glm::vec4& a, const glm::vec4& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The IDAT chunk of `image`'s pixels with `channels` (3: RGB, 4: RGBA) appended to `out`; false, with `out`
// left as it was, where RGB was asked for and a pixel is not opaque.
template <int channels>
bool append_pixels(const Image& image, std::string& out, const std::string& where) {
  const std::size_t w = std::size_t(image.width), h = std::size_t(image.height), start = out.size();
  // The zlib stream straight into one IDAT chunk, its length and CRC filled in at the end.
  out.reserve(out.size() + 12 + w * h / 4 + 4096);
  append_u32(out, 0);
  const std::size_t idat = out.size();
  out.append("IDAT", 4);
  ZlibRunsEncoder deflate(out);
  const std::uint8_t* table = linear_to_srgb8_table();
  const std::uint8_t up = 2;  // the Up filter's type byte, first on each row
  // The row above's bytes (none above the first: zeros), each pixel replaced as its row is encoded.
  std::vector<std::uint8_t> packed(4 * w, 0), filtered(channels * w);
  for (std::size_t y = 0; y < h; ++y) {
    const glm::vec4* row = image.pixels.data() + y * w;
    // The next row on its way into the cache while this one is packed: the scans below are bound by
    // memory (a frame's floats are four times its bytes), and this takes a tenth off the encoding.
    if (y + 1 < h)
      for (std::size_t b = 0; b < w * sizeof(glm::vec4); b += 64)
        __builtin_prefetch(reinterpret_cast<const char*>(row + w) + b);
    // The pixels from the first to the last that differ from the row above, float for float (all of the
    // first row); beyond them the row filters to zeros.
    const glm::vec4* above = y > 0 ? row - w : nullptr;
    std::size_t first = 0, end = w;
    if (above) {
      while (first < w && same_bits(row[first], above[first])) ++first;
      while (end > first && same_bits(row[end - 1], above[end - 1])) --end;
    }
    deflate.add_run(up, 1);
    deflate.add_run(0, channels * first);
    for (std::size_t x = first; x < end; ++x) {
      std::uint8_t* f = &filtered[channels * (x - first)];
      if (above && same_bits(row[x], above[x])) {
        std::memset(f, 0, channels);
        continue;
      }
      std::uint8_t* px = &packed[4 * x];
      std::uint8_t now[4];
      pack_srgb8_pixel(row[x], table, now);
      if (channels == 3 && now[3] != 255) {
        out.resize(start);
        return false;
      }
      for (int k = 0; k < channels; ++k) f[k] = static_cast<std::uint8_t>(now[k] - px[k]);
      std::memcpy(px, now, 4);
    }
    deflate.add(filtered.data(), channels * (end - first));
    deflate.add_run(0, channels * (w - end));
  }
  deflate.finish();
  const std::size_t length = out.size() - idat - 4;
  if (length > kMaxChunk)  // beyond kMaxImagePixels' frames (a deflate grows a frame by a fraction at most)
    throw Error(where, "the image is too large to encode as one PNG", Error::Kind::internal);
  for (int k = 0; k < 4; ++k) out[idat - 4 + std::size_t(k)] = char(length >> (24 - 8 * k));
  append_u32(out, static_cast<std::uint32_t>(
                      crc32_z(0, reinterpret_cast<const Bytef*>(out.data() + idat), out.size() - idat)));
  return true;
}

}  // namespace

std::string encode_png_srgb(const Image& image, const std::string& where) {
  const std::size_t w = static_cast<std::size_t>(std::max(image.width, 0));
  const std::size_t h = static_cast<std::size_t>(std::max(image.height, 0));
  if (w == 0 || h == 0 || image.pixels.size() != w * h)
    throw Error(where, "nothing to encode: the image is empty", Error::Kind::internal);
  // An opaque frame (the first pixel says which to try) as RGB: a quarter fewer bytes to encode and store.
  std::uint8_t corner[4];
  pack_srgb8_pixel(image.pixels[0], linear_to_srgb8_table(), corner);
  for (const int channels : {3, 4}) {
    if (channels == 3 && corner[3] != 255) continue;
    std::string out("\x89PNG\r\n\x1a\n", 8);
    std::string header;
    append_u32(header, static_cast<std::uint32_t>(w));
    append_u32(header, static_cast<std::uint32_t>(h));
    // 8 bits, RGB (2) or RGBA (6), deflate, adaptive filters, not interlaced
    header += {'\x08', channels == 3 ? '\x02' : '\x06', '\x00', '\x00', '\x00'};
    append_chunk(out, "IHDR", header.data(), header.size());
    append_chunk(out, "sRGB", "\x00", 1);  // perceptual intent
    if (!(channels == 3 ? append_pixels<3>(image, out, where) : append_pixels<4>(image, out, where)))
      continue;
    append_chunk(out, "IEND", "", 0);
    return out;
  }
  throw Error(where, "PNG encoding failed", Error::Kind::internal);  // RGBA always succeeds
}

}  // namespace airbrush
