// The PNG encoder and its deflate: every file read back exactly by two decoders that check everything
// (libpng, strict about chunks, CRCs and the zlib stream; and zlib with the filters undone by hand), on
// pictures made to reach each path: runs across a match's 258 limit and across rows, rows the same as the
// one above, noise that fills many blocks, codes the optimal Huffman tree would make deeper than 15 bits,
// opaque pictures as RGB and any other as RGBA.
#include "airbrush/image/png_encoder.h"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "airbrush/core/error.h"
#include "airbrush/image/srgb8.h"
#include "airbrush/image/zlib_runs.h"

namespace airbrush {
namespace {

std::uint32_t big_endian(const std::string& s, std::size_t at) {
  return std::uint32_t(std::uint8_t(s[at])) << 24 | std::uint32_t(std::uint8_t(s[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(s[at + 2])) << 8 | std::uint8_t(s[at + 3]);
}

// The whole of `bytes` inflated by zlib, which checks the stream's Adler-32; fails the test otherwise.
std::string inflate_all(const std::string& bytes, std::size_t expected) {
  std::string out(expected + 1, '\0');
  uLongf n = static_cast<uLongf>(out.size());
  const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &n,
                            reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uLong>(bytes.size()));
  EXPECT_EQ(rc, Z_OK) << "zlib: " << rc;
  out.resize(n);
  return out;
}

// The RGBA bytes of a PNG by hand: chunks and CRCs checked, IDAT inflated, each row's Up filter undone.
std::vector<std::uint8_t> decode_by_hand(const std::string& png, int& channels) {
  EXPECT_EQ(png.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0);
  std::string idat, types;
  std::uint32_t w = 0, h = 0;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t n = big_endian(png, at);
    const std::string type = png.substr(at + 4, 4);
    const auto crc = crc32(0, reinterpret_cast<const Bytef*>(png.data() + at + 4), n + 4);
    EXPECT_EQ(crc, big_endian(png, at + 8 + n)) << type;
    if (type == "IHDR") {
      w = big_endian(png, at + 8), h = big_endian(png, at + 12);
      EXPECT_EQ(png[at + 16], 8) << "bit depth";
      channels = png[at + 17] == 2 ? 3 : png[at + 17] == 6 ? 4 : 0;
    }
    if (type == "IDAT") idat += png.substr(at + 8, n);
    types += type + " ";
    at += 12 + n;
  }
  EXPECT_EQ(types, "IHDR sRGB IDAT IEND ");
  const std::size_t stride = std::size_t(channels) * w;
  const std::string raw = inflate_all(idat, h * (1 + stride));
  EXPECT_EQ(raw.size(), h * (1 + stride));
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4, 255), above(stride, 0);
  for (std::size_t y = 0; y < h && raw.size() == h * (1 + stride); ++y) {
    EXPECT_EQ(raw[y * (1 + stride)], 2) << "the Up filter on row " << y;
    for (std::size_t i = 0; i < stride; ++i) {
      above[i] = static_cast<std::uint8_t>(above[i] + std::uint8_t(raw[y * (1 + stride) + 1 + i]));
      rgba[(y * w + i / channels) * 4 + i % channels] = above[i];
    }
  }
  return rgba;
}

// The RGBA bytes of a PNG as libpng reads it (its simplified API, which checks every CRC and the stream).
std::vector<std::uint8_t> decode_with_libpng(const std::string& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_memory(&image, png.data(), png.size()), 0) << image.message;
  image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(image));
  EXPECT_NE(png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr), 0) << image.message;
  png_image_free(&image);
  return rgba;
}

// Encodes `image` and expects both decoders to give pack_srgb8's bytes exactly, in `channels`.
void expect_exact(const Image& image, int channels, const std::string& what) {
  SCOPED_TRACE(what);
  const std::string png = encode_png_srgb(image, "test");
  std::vector<std::uint8_t> expected(image.pixels.size() * 4);
  pack_srgb8(image, expected.data());
  int found = 0;
  EXPECT_EQ(decode_by_hand(png, found), expected);
  EXPECT_EQ(found, channels);
  EXPECT_EQ(decode_with_libpng(png), expected);
}

Image blank(int w, int h, glm::vec4 c) {
  Image img;
  img.width = w, img.height = h;
  img.pixels.assign(std::size_t(w) * h, c);
  return img;
}

TEST(PngEncoder, OpaquePicturesAsRgbAndOthersAsRgbaReadBackExactly) {
  expect_exact(blank(1, 1, {0.2f, 0.5f, 0.9f, 1.0f}), 3, "one opaque pixel");
  expect_exact(blank(1, 1, {0.2f, 0.5f, 0.9f, 0.5f}), 4, "one translucent pixel");
  expect_exact(blank(1, 1, {0, 0, 0, 0}), 4, "one empty pixel");
  Image late = blank(37, 29, {0.7f, 0.6f, 0.5f, 1.0f});
  late.pixels.back().w = 0.25f;  // met on the last row: the RGB attempt is given up for RGBA
  expect_exact(late, 4, "opaque but for the last pixel");
  Image odd = blank(3, 5, {-1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(), 1.5f});
  odd.pixels[7] = {std::numeric_limits<float>::infinity(), -0.0f, 0.0f, 1.0f};
  expect_exact(odd, 3, "out of range and NaN, clamped as pack_srgb8 clamps them");
}

TEST(PngEncoder, RunsAcrossTheMatchLimitAndRowsLikeTheOneAbove) {
  // A background with a figure: long runs of zeros (Up-filtered rows the same as above), runs of every
  // length from 1 to 700 of one color along a row, and rows that change in their middle only.
  for (const int w : {1, 2, 7, 259, 700}) {
    Image img = blank(w, 40, {0.9f, 0.85f, 0.8f, 1.0f});
    for (int y = 5; y < 30; ++y)
      for (int x = 0; x < std::min(w, y * y); ++x)
        img.pixels[std::size_t(y) * w + x] = {0.1f * float(y % 4), 0.3f, float(x % 3) * 0.4f, 1.0f};
    expect_exact(img, 3, "width " + std::to_string(w));
    for (glm::vec4& p : img.pixels) p.w = 0.5f;
    expect_exact(img, 4, "translucent, width " + std::to_string(w));
  }
}

TEST(PngEncoder, NoiseOverManyBlocksAndAGradient) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Image noise = blank(613, 211, {});
  for (glm::vec4& p : noise.pixels) p = {u(rng), u(rng), u(rng), u(rng)};
  expect_exact(noise, 4, "noise (about sixteen blocks of tokens)");
  Image gradient = blank(320, 240, {});
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      gradient.pixels[std::size_t(y) * 320 + x] = {float(x) / 319.0f, float(y) / 239.0f, 0.5f, 1.0f};
  expect_exact(gradient, 3, "gradient");
}

TEST(PngEncoder, AnEmptyImageIsAnError) {
  Image none;
  EXPECT_THROW(encode_png_srgb(none, "test"), Error);
}

// The deflate stream alone, inflated by zlib.
std::string deflate_stream(const std::vector<std::uint8_t>& bytes) {
  std::string out;
  ZlibRunsEncoder deflate(out);
  deflate.add(bytes.data(), bytes.size());
  deflate.finish();
  return out;
}

TEST(ZlibRunsEncoder, CodesDeeperThanFifteenBitsAreLimited) {
  // Symbol k (1..18) the (k+1)th Fibonacci number of times (1, 2, 3, 5, ...: with the end of block's one
  // code, the whole series), each followed by a 0 so that no two neighbours match (21,888 bytes: one
  // block): an optimal Huffman code for these would be 19 bits deep; deflate allows 15.
  std::vector<std::uint8_t> bytes;
  std::uint32_t a = 1, b = 2;
  for (int k = 1; k <= 18; ++k, std::tie(a, b) = std::make_pair(b, a + b))
    for (std::uint32_t i = 0; i < a; ++i) bytes.insert(bytes.end(), {std::uint8_t(k), 0});
  ASSERT_EQ(bytes.size(), 21888u);
  const std::string z = deflate_stream(bytes);
  EXPECT_EQ(inflate_all(z, bytes.size()), std::string(bytes.begin(), bytes.end()));
}

TEST(ZlibRunsEncoder, RunsOfAnyLengthAndValueAndAnEmptyStream) {
  std::string out;
  {
    ZlibRunsEncoder deflate(out);
    deflate.finish();
  }
  EXPECT_EQ(inflate_all(out, 0), "");
  std::string expected, z;
  ZlibRunsEncoder deflate(z);
  const std::uint8_t some[] = {5, 5, 5, 5, 9, 0, 0, 1};
  for (std::size_t n = 1; n < 800; n += 37) {
    deflate.add_run(std::uint8_t(n % 3), n);
    expected.append(n, char(n % 3));
    deflate.add(some, sizeof some);
    expected.append(reinterpret_cast<const char*>(some), sizeof some);
  }
  deflate.add_run(0, 3'000'000);  // Adler-32's sums in closed form, modulo its base
  expected.append(3'000'000, '\0');
  deflate.add_run(255, 70'001);
  expected.append(70'001, char(255));
  deflate.finish();
  EXPECT_EQ(inflate_all(z, expected.size()), expected);
}

}  // namespace
}  // namespace airbrush
