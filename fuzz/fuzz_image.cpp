// Image decoding (PNG, JPEG, EXR and whatever else stb_image knows), through a file in /dev/shm (OpenEXR
// reads files by name), of images up to 512x512 pixels: a header claiming more is refused as read_image
// refuses one over its limit, so that each input is fast; an EXR also as a multilayer file (its layers by
// name, as Blender's two-layer matcaps are read). Finding the disk is fuzz_lit_sphere's.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "airbrush/core/error.h"
#include "airbrush/image/exr_layers.h"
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
  const bool exr = size >= 4 && data[0] == 0x76 && data[1] == 0x2f && data[2] == 0x31 && data[3] == 0x01;
  try {
    if (exr) airbrush::read_exr_layers(path, 512 * 512);
  } catch (const airbrush::Error&) {
  }
  return 0;
}
