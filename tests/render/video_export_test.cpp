// `airbrush render --turntable N -o X.mp4 / .webm / .gif`: the video, read back by FFmpeg's own tools
// (ffprobe for what it holds, ffmpeg to decode it), against the PNG frames of the same turntable.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/video/gif_palette.h"
#include "render_support.h"
#include "vector_test_support.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;
using test::have, test::q, test::render, test::run;

constexpr int kFrames = 12;
const std::string kView = "builtin:head:32 --size 128x160 --turntable 12";  // a light head: five turntables

// The mean absolute difference of two pictures in sRGB, 0..255 a channel.
double mean_error(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const glm::vec3 d = glm::abs(linear_to_srgb(glm::vec3(a.pixels[i]) * a.pixels[i].w) -
                                 linear_to_srgb(glm::vec3(b.pixels[i]) * b.pixels[i].w));
    sum += (d.x + d.y + d.z) / 3.0;
  }
  return 255.0 * sum / double(a.pixels.size());
}

// The video at `video` holds kFrames frames of 128x160 of `codec` at `fps` ("": not checked), and each
// decoded frame is within `bound` of the PNG frame of the same turntable.
void expect_video_of_the_turntable(const fs::path& dir, const fs::path& video, const std::string& codec,
                                   const std::string& fps, double bound) {
  const auto probe =
      run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
          "stream=codec_name,width,height,nb_read_frames,r_frame_rate -of json " +
          q(video));
  ASSERT_TRUE(probe) << video << " does not open in ffprobe";
  const nlohmann::json stream = nlohmann::json::parse(*probe)["streams"].at(0);
  EXPECT_EQ(stream["codec_name"], codec);
  EXPECT_EQ(stream["width"], 128);
  EXPECT_EQ(stream["height"], 160);
  EXPECT_EQ(stream["nb_read_frames"], std::to_string(kFrames));
  if (!fps.empty()) {
    EXPECT_EQ(stream["r_frame_rate"], fps);
  }
  const fs::path decoded = dir / (video.stem().string() + "_decoded");
  fs::create_directories(decoded);
  ASSERT_TRUE(run("ffmpeg -v error -y -i " + q(video) + " " + q(decoded / "f_%02d.png")));
  double worst = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    char decoded_name[32], png_name[32];  // ffmpeg counts from 1, turntables from 0
    std::snprintf(decoded_name, sizeof decoded_name, "f_%02d.png", i + 1);
    std::snprintf(png_name, sizeof png_name, "png_%04d.png", i);
    const Image frame = read_image((decoded / decoded_name).string()),
                png = read_image((dir / png_name).string());
    ASSERT_EQ(frame.width, png.width);
    worst = std::max(worst, mean_error(frame, png));
  }
  EXPECT_LE(worst, bound) << video << ": the frames against the PNGs, in 1/255";
  std::cout << "[ video ] " << video.filename().string() << ": worst frame " << worst << "/255, "
            << fs::file_size(video) / 1024 << " KB\n";
}

TEST(VideoExport, AGifPaletteHoldsAFewColorsExactlyAndSpreadsOverMany) {
  // 40 colors, each on a block of pixels: each comes back within the 5-bit bins' half step.
  std::vector<std::uint8_t> rgba;
  std::vector<std::array<int, 3>> colors;
  for (int k = 0; k < 40; ++k) colors.push_back({(k * 53) % 256, (k * 97 + 31) % 256, (k * 29 + 200) % 256});
  const int w = 40 * 8, h = 8;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto& c = colors[std::size_t(x / 8)];
      rgba.insert(rgba.end(), {std::uint8_t(c[0]), std::uint8_t(c[1]), std::uint8_t(c[2]), 255});
    }
  const GifPalette palette(rgba.data(), w, h);
  EXPECT_EQ(palette.size(), 40);
  std::vector<std::uint8_t> index(std::size_t(w) * h);
  palette.map(rgba.data(), w, h, index.data(), w);
  for (int x = 0; x < w; ++x) {
    const std::uint32_t argb = palette.argb()[index[std::size_t(x)]];
    const auto& c = colors[std::size_t(x / 8)];
    EXPECT_LE(std::abs(int((argb >> 16) & 255) - c[0]), 8) << x;
    EXPECT_LE(std::abs(int((argb >> 8) & 255) - c[1]), 8) << x;
    EXPECT_LE(std::abs(int(argb & 255) - c[2]), 8) << x;
  }
  // A smooth ramp of thousands of colors: all 256 entries used.
  std::vector<std::uint8_t> ramp;
  for (int i = 0; i < 64 * 64; ++i)
    ramp.insert(ramp.end(), {std::uint8_t(i % 64 * 4), std::uint8_t(i / 64 * 4), std::uint8_t(128), 255});
  EXPECT_EQ(GifPalette(ramp.data(), 64, 64).size(), 256);
}

TEST(VideoExport, TurntablesEncodeToMp4WebmAndGifThatFfmpegReadsBack) {
  if (!have("ffprobe") || !have("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = test::output_dir("video_export");
  render(kView + " -o " + q(dir / "png.png"));  // png_0000.png ...
  render(kView + " -o " + q(dir / "turn.mp4"));
  expect_video_of_the_turntable(dir, dir / "turn.mp4", "h264", "24/1", 3.0);
  render(kView + " --fps 12 --video-crf 20 -o " + q(dir / "turn.webm"));
  expect_video_of_the_turntable(dir, dir / "turn.webm", "vp9", "12/1", 3.0);
  render(kView + " -o " + q(dir / "turn.gif"));  // 256 colors chosen from the first frame
  // GIF's delays are in hundredths of a second: 24 fps is stored as near as they come.
  expect_video_of_the_turntable(dir, dir / "turn.gif", "gif", "", 4.0);  // was 20 with a fixed 3-3-2 palette
  // --frames: the frames asked for, in one file.
  render(kView + " --frames 3:5 -o " + q(dir / "part.mp4"));
  const auto count = run("ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 " +
                         q(dir / "part.mp4"));
  ASSERT_TRUE(count);
  EXPECT_EQ(std::stoi(*count), 3);
  // Every frame, the last included (the MP4 muxer drops a last sample that has no duration).
  render("builtin:head:32 --size 128x160 --turntable 13 -o " + q(dir / "thirteen.mp4"));
  const auto thirteen =
      run("ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 " +
          q(dir / "thirteen.mp4"));
  ASSERT_TRUE(thirteen);
  EXPECT_EQ(std::stoi(*thirteen), 13);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find("airbrush-tmp"), std::string::npos) << entry.path();
}

TEST(VideoExport, WhatAVideoCannotTakeIsAOneLineError) {
  const fs::path dir = test::output_dir("video_errors");
  test::write_file(dir / "kept.mp4", "the old file");
  const auto one_line_error = [&](const std::string& args, const std::string& starts) {
    const test::CliResult r = test::run_cli("render builtin:cube " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("airbrush: " + starts, 0), 0u) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  };
  one_line_error("--size 63x64 --turntable 2 -o " + q(dir / "kept.mp4"),
                 (dir / "kept.mp4").string() + ": H.264");
  one_line_error("--size 64x64 --turntable 2 --video-crf 70 -o " + q(dir / "kept.mp4"), "--video-crf:");
  one_line_error("--size 64x64 --turntable 2 --video-crf 52 -o " + q(dir / "kept.mp4"),
                 "--video-crf: must be from 0 to 51");
  one_line_error("--size 64x64 --turntable 2 --video-crf 10 -o " + q(dir / "x.gif"),
                 "--video-crf: is for H.264 and VP9");
  one_line_error("--size 64x64 --fps 12 -o " + q(dir / "x.png"), "--fps: is for video output");
  one_line_error("--size 64x64 --turntable 2 --fps 0 -o " + q(dir / "kept.mp4"), "--fps:");
  one_line_error("--size 64x64 --turntable 2 --stats -o " + q(dir / "kept.mp4"), "--stats:");
  one_line_error("--size 64x64 --turntable 2 -o " + q(dir / "no-such-folder" / "x.mp4"),
                 (dir / "no-such-folder").string());
  EXPECT_EQ(test::read_file(dir / "kept.mp4"), "the old file")
      << "the old video stays until a new one is whole";
}

}  // namespace
}  // namespace airbrush
