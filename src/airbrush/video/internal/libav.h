// libav: the FFmpeg functions the video writer calls, opened (dlopen) when a video is first written rather
// than linked. Linked, libavcodec and libavformat bring some ninety libraries (x264, vpx, dav1d, ...) that
// the dynamic loader maps at every start of every airbrush command, about 50 ms each time, for the few
// commands that write a video. The headers are still the build's, so the types are checked as usual.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace airbrush::detail {

// Each library's functions that the writer uses (by hand: clang-format does not settle on a layout for
// these lists).
// clang-format off
#define AIRBRUSH_LIBAVUTIL(X) \
  X(av_dict_free) X(av_dict_set) X(av_dict_set_int) X(av_frame_alloc) X(av_frame_free) \
  X(av_frame_get_buffer) X(av_frame_make_writable) X(av_log_set_level) X(av_strerror)
#define AIRBRUSH_LIBSWSCALE(X) \
  X(sws_getContext) X(sws_setColorspaceDetails) X(sws_getCoefficients) X(sws_freeContext) X(sws_scale)
#define AIRBRUSH_LIBAVCODEC(X) \
  X(av_packet_alloc) X(av_packet_free) X(av_packet_rescale_ts) X(avcodec_alloc_context3) \
  X(avcodec_find_encoder_by_name) X(avcodec_free_context) X(avcodec_open2) \
  X(avcodec_parameters_from_context) X(avcodec_receive_packet) X(avcodec_send_frame)
#define AIRBRUSH_LIBAVFORMAT(X) \
  X(av_interleaved_write_frame) X(av_write_trailer) X(avformat_alloc_output_context2) \
  X(avformat_free_context) X(avformat_new_stream) X(avformat_write_header) X(avio_closep) X(avio_open)
// clang-format on

struct LibAv {
#define AIRBRUSH_POINTER(name) decltype(&::name) name = nullptr;
  AIRBRUSH_LIBAVUTIL(AIRBRUSH_POINTER)
  AIRBRUSH_LIBSWSCALE(AIRBRUSH_POINTER)
  AIRBRUSH_LIBAVCODEC(AIRBRUSH_POINTER)
  AIRBRUSH_LIBAVFORMAT(AIRBRUSH_POINTER)
#undef AIRBRUSH_POINTER
};

/// The functions, the libraries opened on the first call (by the sonames the build's headers name:
/// libavcodec.so.59 for FFmpeg 5.1). Throws Error("video", reason) naming the library or function missing.
const LibAv& libav();

}  // namespace airbrush::detail
