#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>

#include <glm/geometric.hpp>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/image/blur.h"
#include "airbrush/image/image_io.h"
#include "airbrush/image/push_pull.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

// A PNG signature and an IHDR chunk claiming width x height (the CRC is not checked by the header probe).
std::string png_header(std::uint32_t w, std::uint32_t h) {
  std::string s = "\x89PNG\r\n\x1a\n";
  auto be32 = [&](std::uint32_t v) {
    for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
  };
  be32(13);
  s += "IHDR";
  be32(w);
  be32(h);
  s += std::string("\x08\x06\x00\x00\x00", 5);
  be32(0);
  return s;
}

TEST(ImageIo, PngAndExrRoundTrip) {
  const auto dir = test::output_dir("image_io");
  Image img(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) img.at(x, y) = {x / 4.0f, y / 2.0f, 0.25f, (x + y) % 2 ? 1.0f : 0.5f};
  write_image(img, (dir / "a.png").string());
  write_image(img, (dir / "a.exr").string());
  const Image png = read_image((dir / "a.png").string());
  const Image exr = read_image((dir / "a.exr").string());
  ASSERT_EQ(png.width, 5);
  ASSERT_EQ(exr.height, 3);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(png.pixels[i][k], img.pixels[i][k], 0.01f);
      EXPECT_NEAR(exr.pixels[i][k], img.pixels[i][k], 1e-3f);
    }
  }
  // No temporary files are left beside the output.
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(ImageIo, SavesReplaceTheOldFileRatherThanWritingIntoIt) {
  const auto dir = test::output_dir("image_io_replace");
  const Image img(4, 4, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
  for (const char* name : {"a.png", "a.exr"})
    test::expect_save_replaces(dir / name, [&] { write_image(img, (dir / name).string()); });
}

TEST(ImageIo, SixteenBitGrayAndPalettePngs) {
  const auto dir = test::output_dir("image_png_kinds");
  Image img(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) img.at(x, y) = glm::vec4(glm::vec3(x / 7.0f), 1.0f);
  write_image(img, (dir / "src.png").string());
  const std::string src = (dir / "src.png").string();
  ASSERT_EQ(std::system(("convert '" + src + "' -depth 16 '" + (dir / "d16.png").string() + "'").c_str()), 0);
  ASSERT_EQ(std::system(
                ("convert '" + src + "' -colorspace Gray -depth 8 'PNG8:" + (dir / "gray.png").string() + "'")
                    .c_str()),
            0);
  ASSERT_EQ(
      std::system(("convert '" + src + "' -colors 8 'PNG8:" + (dir / "pal.png").string() + "'").c_str()), 0);
  for (const char* name : {"d16.png", "gray.png", "pal.png"}) {
    const Image r = read_image((dir / name).string());
    ASSERT_EQ(r.width, 8) << name;
    EXPECT_NEAR(r.at(7, 3).x, 1.0f, 0.02f) << name;
    EXPECT_NEAR(r.at(0, 3).y, 0.0f, 0.02f) << name;
    EXPECT_NEAR(r.at(4, 4).w, 1.0f, 1e-6f) << name;
  }
}

TEST(ImageIo, BadImagesAreOneLineErrors) {
  const auto dir = test::output_dir("image_bad");
  auto expect_error = [&](const std::string& path, const std::string& fragment) {
    try {
      read_image(path);
      ADD_FAILURE() << path << " was read";
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), path);
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error((dir / "missing.png").string(), "no such file");
  test::write_file(dir / "empty.png", "");
  expect_error((dir / "empty.png").string(), "empty");
  test::write_file(dir / "huge.png", png_header(100000, 100000));
  expect_error((dir / "huge.png").string(), "over the limit");
  test::write_file(dir / "zero.png", png_header(0, 10));
  expect_error((dir / "zero.png").string(), "");
  test::write_file(dir / "garbage.jpg", std::string(1000, '\x42'));
  expect_error((dir / "garbage.jpg").string(), "not a readable image");
  test::write_file(dir / "garbage.exr", std::string("\x76\x2f\x31\x01", 4) + std::string(100, '\x07'));
  expect_error((dir / "garbage.exr").string(), "EXR");
  Image img(64, 64, glm::vec4(0.5f));
  write_image(img, (dir / "ok.png").string());
  std::ifstream in(dir / "ok.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  test::write_file(dir / "truncated.png", bytes.substr(0, bytes.size() / 2));
  expect_error((dir / "truncated.png").string(), "corrupt or truncated");
  EXPECT_THROW(write_image(img, (dir / "nofolder" / "x.png").string()), Error);
  EXPECT_THROW(write_image(img, (dir / "x.bmp").string()), Error);
}

TEST(PushPull, ConstantFieldComesBackExactlyEverywhere) {
  SampleGrid g(64, 48);
  for (int i = 0; i < 40; ++i) g.splat(3.0f + (i * 37) % 60, 2.0f + (i * 17) % 44, {0.3f, 0.6f, 0.9f}, 0.7f);
  for (const glm::vec3& c : push_pull(g)) {
    ASSERT_NEAR(c.x, 0.3f, 1e-5f);
    ASSERT_NEAR(c.z, 0.9f, 1e-5f);
  }
}

TEST(PushPull, LinearFieldIsReproducedBetweenSamples) {
  SampleGrid g(128, 128);
  auto field = [](float x, float y) { return glm::vec3(x / 128.0f, y / 128.0f, 0.5f + 0.002f * (x - y)); };
  for (int y = 2; y < 128; y += 6)
    for (int x = 2; x < 128; x += 6) g.splat(x + 0.5f, y + 0.5f, field(x + 0.5f, y + 0.5f));
  const auto out = push_pull(g);
  double err = 0;
  int n = 0;
  for (int y = 16; y < 112; ++y)
    for (int x = 16; x < 112; ++x) {
      const glm::vec3 c = out[std::size_t(y) * 128 + x];
      ASSERT_TRUE(std::isfinite(c.x + c.y + c.z));
      err += glm::length(c - field(x + 0.5f, y + 0.5f));
      ++n;
    }
  EXPECT_LT(err / n, 0.01);
}

TEST(PushPull, EmptyGridGivesZerosNotNaN) {
  SampleGrid g(10, 7);
  for (const glm::vec3& c : push_pull(g)) EXPECT_EQ(c, glm::vec3(0.0f));
}

TEST(Blur, KeepsConstantsAndSpreadsAPoint) {
  Image img(31, 31, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
  gaussian_blur(img, 3.0f);
  EXPECT_NEAR(img.at(0, 0).x, 0.2f, 1e-5f);
  Image dot(31, 31, glm::vec4(0, 0, 0, 1));
  dot.at(15, 15) = {1, 1, 1, 1};
  gaussian_blur(dot, 2.0f);
  EXPECT_GT(dot.at(17, 15).x, 0.0f);
  EXPECT_LT(dot.at(15, 15).x, 0.1f);
  // Transparent pixels do not bleed their color in.
  Image half(20, 1, glm::vec4(1, 0, 0, 1));
  for (int x = 10; x < 20; ++x) half.at(x, 0) = {0, 1, 0, 0};
  gaussian_blur(half, 2.0f);
  EXPECT_NEAR(half.at(9, 0).x, 1.0f, 1e-5f);
  EXPECT_LT(half.at(11, 0).w, 0.5f);
}

TEST(Blur, WithinARectangleEqualsTheWholeImagesBlurWhereOutsideIsOneColor) {
  // A frame: background everywhere but a drawn patch; the blur within the patch grown by its reach.
  const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
  Image frame(90, 70, background);
  for (int y = 20; y < 41; ++y)
    for (int x = 50; x < 77; ++x) frame.at(x, y) = {float(x % 7) / 7.0f, float(y % 5) / 5.0f, 0.5f, 1.0f};
  for (const float sigma : {0.8f, 2.5f}) {
    Image whole = frame, part = frame;
    gaussian_blur_premultiplied(whole, sigma);
    const int r = gaussian_radius(sigma);
    EXPECT_EQ(r, int(std::ceil(3.0f * sigma)));
    gaussian_blur_premultiplied(part, sigma, {50 - r, 20 - r, 77 + r, 41 + r});
    for (int y = 0; y < 70; ++y)
      for (int x = 0; x < 90; ++x)
        for (int c = 0; c < 4; ++c)
          ASSERT_NEAR(part.at(x, y)[c], whole.at(x, y)[c], 1e-5f) << x << "," << y << " sigma " << sigma;
  }
  // Clamped to the image: a rectangle past its edges blurs what lies inside.
  Image a = frame, b = frame;
  gaussian_blur_premultiplied(a, 1.5f);
  gaussian_blur_premultiplied(b, 1.5f, {-10, -10, 200, 200});
  EXPECT_EQ(a.pixels, b.pixels);
  gaussian_blur_premultiplied(b, 1.5f, {5, 5, 5, 9});  // empty: nothing
  EXPECT_EQ(a.pixels, b.pixels);
}

// The blur of `r` (clamped to the image) written out plainly: across, then down, its edges clamped.
Image plain_blur(const Image& image, float sigma, const glm::ivec4& r) {
  const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
  const int x1 = std::min(r.z, image.width), y1 = std::min(r.w, image.height);
  Image across = image, out = image;
  if (sigma <= 0.0f) return out;
  const std::vector<float> k = gaussian_kernel(sigma);
  const int radius = int(k.size() / 2);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      glm::vec4 sum(0.0f);
      for (int i = -radius; i <= radius; ++i)
        sum += k[i + radius] * image.at(std::clamp(x + i, x0, x1 - 1), y);
      across.at(x, y) = sum;
    }
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      glm::vec4 sum(0.0f);
      for (int i = -radius; i <= radius; ++i)
        sum += k[i + radius] * across.at(x, std::clamp(y + i, y0, y1 - 1));
      out.at(x, y) = sum;
    }
  return out;
}

TEST(Blur, RowByRowEqualsThePlainBlurAndTheBlurInPlace) {
  // Rectangles taller and shorter than a band and than the kernel, narrower than four pixels, past the
  // image's edges; each row handed over once; the image untouched; in place, the same to the bit.
  Image frame(300, 257, glm::vec4(0.0f));
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x)
      frame.at(x, y) = {float((x * 7 + y * 3) % 11) / 11.0f, float(y % 5) / 5.0f, float(x % 3) / 3.0f,
                        float((x + y) % 4) / 3.0f};
  const glm::ivec4 rectangles[] = {
      {0, 0, 300, 257}, {10, 20, 13, 240}, {-5, 100, 400, 104}, {40, 3, 290, 200}, {7, 7, 8, 8}};
  for (const float sigma : {0.0f, 0.8f, 2.5f, 9.0f})
    for (const glm::ivec4& r : rectangles) {
      const Image expected = plain_blur(frame, sigma, r);
      Image in_place = frame;
      gaussian_blur_premultiplied(in_place, sigma, r);
      const Image before = frame;
      Image got = frame;
      std::vector<int> seen(std::size_t(frame.height), 0);
      const int x0 = std::max(r.x, 0), x1 = std::min(r.z, frame.width);
      std::mutex m;
      gaussian_blur_premultiplied_rows(frame, sigma, r, [&](int y, const glm::vec4* row) {
        std::lock_guard<std::mutex> lock(m);
        ++seen[std::size_t(y)];
        std::copy_n(row, x1 - x0, &got.at(x0, y));
      });
      for (int y = 0; y < frame.height; ++y) {
        const bool inside = y >= std::max(r.y, 0) && y < std::min(r.w, frame.height);
        ASSERT_EQ(seen[std::size_t(y)], inside ? 1 : 0) << "row " << y << " sigma " << sigma;
      }
      ASSERT_EQ(frame.pixels, before.pixels);
      ASSERT_EQ(got.pixels, in_place.pixels) << "sigma " << sigma << " rectangle " << r.x << "," << r.y;
      for (std::size_t i = 0; i < got.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
          ASSERT_NEAR(got.pixels[i][c], expected.pixels[i][c], 1e-5f)
              << "pixel " << i << " sigma " << sigma << " rectangle " << r.x << "," << r.y;
    }
}

}  // namespace
}  // namespace airbrush
