#include "airbrush/video/internal/libav.h"

#include <dlfcn.h>

#include <string>

#include "airbrush/core/error.h"

namespace airbrush::detail {
namespace {

// Opens a library by its name and major version ("libavcodec.so.59").
void* open_library(const char* name, int major) {
  const std::string soname = std::string(name) + ".so." + std::to_string(major);
  void* library = dlopen(soname.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library)
    throw Error("video", "cannot load " + soname + ", which writing a video needs (Debian: apt-get install " +
                             name + std::to_string(major) + ")");
  return library;
}

template <typename Pointer>
void find(void* library, const char* symbol, Pointer& pointer) {
  pointer = reinterpret_cast<Pointer>(dlsym(library, symbol));
  if (!pointer)
    throw Error("video", std::string("the FFmpeg libraries have no ") + symbol + " (another version?)");
}

LibAv load() {
  LibAv av;
  void* avutil = open_library("libavutil", LIBAVUTIL_VERSION_MAJOR);
  void* swscale = open_library("libswscale", LIBSWSCALE_VERSION_MAJOR);
  void* avcodec = open_library("libavcodec", LIBAVCODEC_VERSION_MAJOR);
  void* avformat = open_library("libavformat", LIBAVFORMAT_VERSION_MAJOR);
#define AIRBRUSH_FIND_IN_LIBAVUTIL(name) find(avutil, #name, av.name);
#define AIRBRUSH_FIND_IN_LIBSWSCALE(name) find(swscale, #name, av.name);
#define AIRBRUSH_FIND_IN_LIBAVCODEC(name) find(avcodec, #name, av.name);
#define AIRBRUSH_FIND_IN_LIBAVFORMAT(name) find(avformat, #name, av.name);
  AIRBRUSH_LIBAVUTIL(AIRBRUSH_FIND_IN_LIBAVUTIL)
  AIRBRUSH_LIBSWSCALE(AIRBRUSH_FIND_IN_LIBSWSCALE)
  AIRBRUSH_LIBAVCODEC(AIRBRUSH_FIND_IN_LIBAVCODEC)
  AIRBRUSH_LIBAVFORMAT(AIRBRUSH_FIND_IN_LIBAVFORMAT)
#undef AIRBRUSH_FIND_IN_LIBAVUTIL
#undef AIRBRUSH_FIND_IN_LIBSWSCALE
#undef AIRBRUSH_FIND_IN_LIBAVCODEC
#undef AIRBRUSH_FIND_IN_LIBAVFORMAT
  return av;  // the libraries stay open for the process
}

}  // namespace

const LibAv& libav() {
  static const LibAv av = load();
  return av;
}

}  // namespace airbrush::detail
