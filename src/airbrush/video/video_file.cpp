#include "airbrush/video/video_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <thread>
#include <vector>

#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/image/color.h"
#include "airbrush/video/gif_palette.h"
#include "airbrush/video/internal/libav.h"

namespace airbrush {
namespace {

struct VideoFormat {
  const char* extension;
  const char* muxer;
  const char* encoder;
  const char* codec;  // as the messages name it
  AVPixelFormat pixels;
  int default_crf, max_crf;  // -1: none
};

// H.264 and VP9 are 4:2:0 here, what every player plays; GIF is 256 colors chosen for the pictures
// (gif_palette.h).
constexpr std::array<VideoFormat, 3> kFormats = {{
    {".mp4", "mp4", "libx264", "H.264", AV_PIX_FMT_YUV420P, 20, 51},
    {".webm", "webm", "libvpx-vp9", "VP9", AV_PIX_FMT_YUV420P, 31, 63},
    {".gif", "gif", "gif", "GIF", AV_PIX_FMT_PAL8, -1, -1},
}};

const VideoFormat* format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  for (const VideoFormat& f : kFormats)
    if (ext == f.extension) return &f;
  return nullptr;
}

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  detail::libav().av_strerror(code, text, sizeof text);
  return text;
}

// The format of `path`, checked against this libavcodec and `settings`.
const VideoFormat& checked_format(const std::string& path, int width, int height,
                                  const VideoSettings& settings) {
  const VideoFormat* f = format_of(path);
  if (!f) throw Error(path, "not a video file airbrush writes (.mp4, .webm or .gif)");
  if (!detail::libav().avcodec_find_encoder_by_name(f->encoder))
    throw Error(path, std::string("this build's libavcodec has no ") + f->codec + " encoder (" + f->encoder +
                          "); write another of .mp4, .webm, .gif, or PNG frames");
  if (settings.fps < 1 || settings.fps > 240) throw Error::in_field("fps", "must be from 1 to 240");
  if (settings.crf != -1 && f->max_crf < 0)
    throw Error::in_field("video_crf", std::string("is for H.264 and VP9; a GIF has no rate factor"));
  if (settings.crf != -1 && (settings.crf < 0 || settings.crf > f->max_crf))
    throw Error::in_field(
        "video_crf", std::string("must be from 0 to ") + std::to_string(f->max_crf) + " for " + f->codec);
  if (f->pixels == AV_PIX_FMT_YUV420P && (width % 2 || height % 2))
    throw Error(path, std::string(f->codec) + " here is 4:2:0, which needs an even width and height, not " +
                          std::to_string(width) + "x" + std::to_string(height));
  return *f;
}

}  // namespace

bool is_video_path(const std::string& path) {
  return format_of(path) != nullptr;
}

void check_video_output(const std::string& path, int width, int height, const VideoSettings& settings) {
  checked_format(path, width, height, settings);
}

struct VideoWriter::State {
  std::string path;
  int width = 0, height = 0;
  AVFormatContext* container = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* convert = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::vector<std::uint8_t> rgba;
  std::optional<GifPalette> palette;  ///< a GIF's colors, chosen from its first frame
  std::int64_t next_pts = 0;
  bool finished = false;

  ~State() {
    if (container && container->pb) detail::libav().avio_closep(&container->pb);
    detail::libav().avformat_free_context(container);
    detail::libav().avcodec_free_context(&encoder);
    detail::libav().sws_freeContext(convert);
    detail::libav().av_frame_free(&frame);
    detail::libav().av_packet_free(&packet);
  }

  void check(int code, const char* doing) const {
    if (code < 0) throw Error(path, std::string("cannot ") + doing + " (" + av_error(code) + ")");
  }

  // Sends `f` (nullptr: the end) to the encoder and writes every packet it gives back.
  void send(const AVFrame* f) {
    check(detail::libav().avcodec_send_frame(encoder, f), "encode a frame");
    for (;;) {
      const int got = detail::libav().avcodec_receive_packet(encoder, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "encode a frame");
      // Each frame lasts one tick: without a duration the MP4 muxer gives the last sample none, and its edit
      // list then leaves that frame out (25 frames came back as 24).
      if (packet->duration <= 0) packet->duration = 1;
      detail::libav().av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(detail::libav().av_interleaved_write_frame(container, packet), "write the video");
    }
  }

  void open(const VideoFormat& f, const VideoSettings& settings) {
    check(detail::libav().avformat_alloc_output_context2(&container, nullptr, f.muxer, path.c_str()),
          "start the video");
    const AVCodec* codec = detail::libav().avcodec_find_encoder_by_name(f.encoder);
    stream = detail::libav().avformat_new_stream(container, nullptr);
    encoder = detail::libav().avcodec_alloc_context3(codec);
    frame = detail::libav().av_frame_alloc();
    packet = detail::libav().av_packet_alloc();
    if (!stream || !encoder || !frame || !packet)
      throw Error(path, "out of memory starting the video", Error::Kind::internal);
    encoder->width = width, encoder->height = height;
    encoder->time_base = AVRational{1, settings.fps};
    encoder->framerate = AVRational{settings.fps, 1};
    encoder->pix_fmt = f.pixels;
    if (f.pixels == AV_PIX_FMT_YUV420P) {
      encoder->color_range = AVCOL_RANGE_MPEG;
      encoder->colorspace = AVCOL_SPC_BT709;
      encoder->color_primaries = AVCOL_PRI_BT709;
      encoder->color_trc = AVCOL_TRC_IEC61966_2_1;  // the pictures are sRGB
    }
    if (container->oformat->flags & AVFMT_GLOBALHEADER) encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* options = nullptr;
    const int crf = settings.crf >= 0 ? settings.crf : f.default_crf;
    if (crf >= 0) detail::libav().av_dict_set_int(&options, "crf", crf, 0);
    // Speed first: a turntable is encoded while it renders, on the CPU.
    if (f.encoder == std::string("libx264")) detail::libav().av_dict_set(&options, "preset", "veryfast", 0);
    if (f.encoder == std::string("libvpx-vp9")) {
      detail::libav().av_dict_set(&options, "b", "0", 0);  // constant quality
      detail::libav().av_dict_set(&options, "deadline", "realtime", 0);
      detail::libav().av_dict_set(&options, "cpu-used", "8", 0);
      detail::libav().av_dict_set(&options, "row-mt", "1", 0);
    }
    // x264 on the writer's thread alone where cores are few: its own threads, at normal priority, preempt
    // the renderer's (on two cores a 360-frame turntable took 1.25 times its PNGs' time with them, 1.20
    // without); on more cores it keeps them, or it would be what the frames wait for.
    if (f.encoder == std::string("libx264") && std::thread::hardware_concurrency() <= 4)
      encoder->thread_count = 1;
    const int opened = detail::libav().avcodec_open2(encoder, codec, &options);
    detail::libav().av_dict_free(&options);
    check(opened, "start the encoder");
    check(detail::libav().avcodec_parameters_from_context(stream->codecpar, encoder), "start the video");
    stream->time_base = encoder->time_base;
    check(detail::libav().avio_open(&container->pb, path.c_str(), AVIO_FLAG_WRITE), "write the file");
    check(detail::libav().avformat_write_header(container, nullptr), "write the video's header");
    frame->format = f.pixels, frame->width = width, frame->height = height;
    check(detail::libav().av_frame_get_buffer(frame, 0), "make a frame");
    rgba.resize(std::size_t(width) * height * 4);
    if (f.pixels == AV_PIX_FMT_PAL8) return;  // mapped to its palette by GifPalette, not by swscale
    convert = detail::libav().sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, f.pixels,
                                             SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr,
                                             nullptr, nullptr);
    if (!convert) throw Error(path, "cannot convert the frames for the encoder", Error::Kind::internal);
    if (f.pixels == AV_PIX_FMT_YUV420P)  // full-range sRGB in, BT.709 limited range out
      detail::libav().sws_setColorspaceDetails(convert, detail::libav().sws_getCoefficients(SWS_CS_ITU709), 1,
                                               detail::libav().sws_getCoefficients(SWS_CS_ITU709), 0, 0,
                                               1 << 16, 1 << 16);
  }
};

VideoWriter::VideoWriter(const std::string& path, const std::string& format_path, int width, int height,
                         const VideoSettings& settings)
    : state_(std::make_unique<State>()) {
  detail::libav().av_log_set_level(
      AV_LOG_QUIET);  // the encoders' banners and statistics; failures come back as Errors
  const VideoFormat& f = checked_format(format_path, width, height, settings);
  state_->path = path, state_->width = width, state_->height = height;
  state_->open(f, settings);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::add(const Image& image) {
  State& s = *state_;
  if (image.width != s.width || image.height != s.height)
    throw Error(s.path,
                "a frame of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    " in a video of " + std::to_string(s.width) + "x" + std::to_string(s.height),
                Error::Kind::internal);
  // Over black, in sRGB. A pixel the same as the one above, float for float (a frame's background, most
  // of it), takes that one's bytes: a row converted costs 4 ms a 1024x1280 frame, a row copied a tenth.
  const std::uint8_t* table = linear_to_srgb8_table();
  const std::size_t w = std::size_t(s.width);
  for (std::size_t y = 0; y < std::size_t(s.height); ++y) {
    const glm::vec4* row = &image.pixels[y * w];
    const glm::vec4* above = y > 0 ? row - w : nullptr;
    std::uint8_t* out = &s.rgba[4 * y * w];
    const std::uint8_t* out_above = y > 0 ? out - 4 * w : nullptr;
    if (above && std::memcmp(row, above, w * sizeof(glm::vec4)) == 0) {
      std::memcpy(out, out_above, 4 * w);
      continue;
    }
    for (std::size_t x = 0; x < w; ++x, out += 4) {
      const glm::vec4& p = row[x];
      if (above && std::memcmp(&p, &above[x], sizeof p) == 0) {
        std::memcpy(out, out_above + 4 * x, 4);
        continue;
      }
      const float a = std::clamp(p.w, 0.0f, 1.0f);
      out[0] = linear_to_srgb8(p.x * a, table), out[1] = linear_to_srgb8(p.y * a, table);
      out[2] = linear_to_srgb8(p.z * a, table), out[3] = 255;
    }
  }
  s.check(detail::libav().av_frame_make_writable(s.frame), "make a frame");
  if (!s.convert) {  // a GIF: its palette, from the first frame, and each frame mapped to it
    if (!s.palette) s.palette.emplace(s.rgba.data(), s.width, s.height);
    s.palette->map(s.rgba.data(), s.width, s.height, s.frame->data[0], s.frame->linesize[0]);
    std::memcpy(s.frame->data[1], s.palette->argb().data(), 256 * sizeof(std::uint32_t));
  } else {
    const std::uint8_t* source[1] = {s.rgba.data()};
    const int stride[1] = {4 * s.width};
    detail::libav().sws_scale(s.convert, source, stride, 0, s.height, s.frame->data, s.frame->linesize);
  }
  s.frame->pts = s.next_pts++;
  s.send(s.frame);
}

void VideoWriter::finish() {
  State& s = *state_;
  if (s.finished) return;
  s.send(nullptr);
  s.check(detail::libav().av_write_trailer(s.container), "finish the video");
  s.check(detail::libav().avio_closep(&s.container->pb), "finish the file");
  s.finished = true;
}

int VideoWriter::frames() const {
  return static_cast<int>(state_->next_pts);
}

}  // namespace airbrush
