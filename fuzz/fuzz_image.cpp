// Image decoding (PNG, JPEG, EXR and whatever else stb_image knows), through a file in /dev/shm (OpenEXR
// reads files by name), of images up to 512x512 pixels: a header claiming more is refused as read_image
// refuses one over its limit, so that each input is fast. Finding the disk is fuzz_lit_sphere's.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "airbrush/core/error.h"
#include "airbrush/image/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/dev/shm/airbrush_fuzz_image_" + std::to_string(::getpid());
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    airbrush::read_image(path, 512 * 512);
  } catch (const airbrush::Error&) {
  }
  return 0;
}
