// Finding a lit sphere's disk in a painting and building a map from it, over small images made straight from
// the bytes (no decoding, so each input is fast): byte 0 and 1 the size (1 to 64 a side), then 4 bytes a
// pixel, sRGB with alpha, missing pixels black.
#include <cstdint>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/shading/lit_sphere.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const int w = 1 + data[0] % 64, h = 1 + data[1] % 64;
  airbrush::Image image(w, h);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const std::size_t at = 2 + 4 * i;
    const auto byte = [&](std::size_t k) { return at + k < size ? data[at + k] / 255.0f : 0.0f; };
    image.pixels[i] = {airbrush::srgb_to_linear(byte(0)), airbrush::srgb_to_linear(byte(1)),
                       airbrush::srgb_to_linear(byte(2)), byte(3)};
  }
  try {
    const airbrush::Circle disk = airbrush::find_disk(image, "fuzz");
    airbrush::from_lit_sphere(image, disk, 16, airbrush::Parameterization::orthographic, "fuzz");
  } catch (const airbrush::Error&) {
  }
  return 0;
}
