#include "airbrush/image/image_io.h"

#include <ImfArray.h>
#include <ImfHeader.h>
#include <ImfRgbaFile.h>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/core/read_file.h"
#include "airbrush/image/color.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

void check_size(long long w, long long h, const std::string& path, long long max_pixels) {
  max_pixels = std::min(max_pixels, kMaxImagePixels);
  if (w <= 0 || h <= 0) throw Error(path, "image has zero size");
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > max_pixels)
    throw Error(path, "image is " + std::to_string(w) + "x" + std::to_string(h) + ", over the limit of " +
                          std::to_string(kMaxImageSide) + " a side and " + std::to_string(max_pixels) +
                          " pixels");
}

Image read_exr(const std::string& path, long long max_pixels) {
  try {
    Imf::RgbaInputFile file(path.c_str());
    const Imath::Box2i dw = file.dataWindow();
    const long long w = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long h = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    check_size(w, h, path, max_pixels);
    // A data window larger than the pixels the file holds: OpenEXR would leave the missing lines unread.
    if (!file.isComplete())
      throw Error(path, "EXR file is incomplete: it holds fewer pixels than its header claims");
    Imf::Array2D<Imf::Rgba> px(h, w);
    for (long long y = 0; y < h; ++y)
      for (long long x = 0; x < w; ++x) px[y][x] = Imf::Rgba(0.0f, 0.0f, 0.0f, 0.0f);
    file.setFrameBuffer(&px[0][0] - dw.min.x - dw.min.y * w, 1, static_cast<std::size_t>(w));
    file.readPixels(dw.min.y, dw.max.y);
    Image img(static_cast<int>(w), static_cast<int>(h));
    const bool has_alpha = (file.channels() & Imf::WRITE_A) != 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const Imf::Rgba& p = px[y][x];
        glm::vec4 c(float(p.r), float(p.g), float(p.b), has_alpha ? float(p.a) : 1.0f);
        for (int k = 0; k < 4; ++k)
          if (!std::isfinite(c[k])) c[k] = 0.0f;
        img.at(x, y) = c;
      }
    return img;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    std::string msg = e.what();
    throw Error(path, "not a readable EXR file (" + msg.substr(0, msg.find('\n')) + ")");
  }
}

}  // namespace

Image read_image(const std::string& path, long long max_pixels) {
  const std::string bytes = read_file_bytes(path, "an image");
  if (bytes.size() >= 4 && static_cast<unsigned char>(bytes[0]) == 0x76 &&
      static_cast<unsigned char>(bytes[1]) == 0x2f && static_cast<unsigned char>(bytes[2]) == 0x31 &&
      static_cast<unsigned char>(bytes[3]) == 0x01)
    return read_exr(path, max_pixels);
  return decode_image(bytes, path, max_pixels);
}

Image decode_image(std::string_view bytes, const std::string& path, long long max_pixels) {
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int len = static_cast<int>(std::min<std::size_t>(bytes.size(), 0x7fffffff));
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &channels)) {
    // stb_image refuses a PNG over 1 GiB of pixels without saying why; read the size from the IHDR chunk.
    if (bytes.size() >= 24 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
        bytes.compare(12, 4, "IHDR") == 0) {
      auto be32 = [&](std::size_t at) {
        return (static_cast<long long>(static_cast<unsigned char>(bytes[at])) << 24) |
               (static_cast<unsigned char>(bytes[at + 1]) << 16) |
               (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
      };
      check_size(be32(16), be32(20), path, max_pixels);
    }
    throw Error(path, std::string("not a readable image (") + stbi_failure_reason() + ")");
  }
  check_size(w, h, path, max_pixels);
  Image img(w, h);
  if (stbi_is_16_bit_from_memory(data, len)) {
    stbi_us* px = stbi_load_16_from_memory(data, len, &w, &h, &channels, 4);
    if (!px)
      throw Error(path, std::string("image data is corrupt or truncated (") + stbi_failure_reason() + ")");
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
      img.pixels[i] = {srgb_to_linear(px[4 * i] / 65535.0f), srgb_to_linear(px[4 * i + 1] / 65535.0f),
                       srgb_to_linear(px[4 * i + 2] / 65535.0f), px[4 * i + 3] / 65535.0f};
    stbi_image_free(px);
  } else {
    stbi_uc* px = stbi_load_from_memory(data, len, &w, &h, &channels, 4);
    if (!px)
      throw Error(path, std::string("image data is corrupt or truncated (") + stbi_failure_reason() + ")");
    float lut[256];
    for (int i = 0; i < 256; ++i) lut[i] = srgb_to_linear(i / 255.0f);
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
      img.pixels[i] = {lut[px[4 * i]], lut[px[4 * i + 1]], lut[px[4 * i + 2]], px[4 * i + 3] / 255.0f};
    stbi_image_free(px);
  }
  return img;
}

void write_image(const Image& image, const std::string& path) {
  if (image.empty()) throw Error(path, "nothing to write: the image is empty", Error::Kind::internal);
  const std::string ext = lower_extension(path);
  if (ext == ".exr") {
    replace_file_atomically(path, [&](const std::string& temp) {
      std::vector<Imf::Rgba> px(image.pixels.size());
      for (std::size_t i = 0; i < px.size(); ++i) {
        const glm::vec4& c = image.pixels[i];
        px[i] = Imf::Rgba(c.x, c.y, c.z, c.w);
      }
      try {
        Imf::RgbaOutputFile file(temp.c_str(), image.width, image.height, Imf::WRITE_RGBA);
        file.setFrameBuffer(px.data(), 1, static_cast<std::size_t>(image.width));
        file.writePixels(image.height);
      } catch (const std::exception& e) {
        throw Error(path, std::string("cannot write EXR (") + e.what() + ")", Error::Kind::cannot_write);
      }
    });
    return;
  }
  if (ext != ".png") throw Error(path, "unsupported output format '" + ext + "' (use .png or .exr)");
  const std::string encoded = encode_png_srgb(image, path);
  write_file_atomically(path, encoded);
}

}  // namespace airbrush
