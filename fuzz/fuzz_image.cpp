// Image reading (PNG, JPEG, EXR and whatever else stb_image knows), through a file in /dev/shm (OpenEXR reads
// files by name); an image that reads is also found as a lit sphere.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "airbrush/core/error.h"
#include "airbrush/image/image_io.h"
#include "airbrush/shading/lit_sphere.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/dev/shm/airbrush_fuzz_image_" + std::to_string(::getpid());
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const airbrush::Image img = airbrush::read_image(path);
    if (img.width * img.height <= 256 * 256) airbrush::find_disk(img, "fuzz");
  } catch (const airbrush::Error&) {
  }
  return 0;
}
