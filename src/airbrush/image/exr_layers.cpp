#include "airbrush/image/exr_layers.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "airbrush/core/read_file.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

int component_of(const std::string& channel) {
  static const std::string names = "RGBA";
  return channel.size() == 1 && names.find(channel[0]) != std::string::npos ? int(names.find(channel[0]))
                                                                            : -1;
}

}  // namespace

std::vector<ExrLayer> read_exr_layers(const std::string& path, long long max_pixels) {
  read_file_bytes(path, "an EXR file");  // a regular file of a sane size, or the usual one-line error
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const long long w = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long h = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    max_pixels = std::min(max_pixels, kMaxImagePixels);
    if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide || w * h > max_pixels)
      throw Error(path, "image is " + std::to_string(w) + "x" + std::to_string(h) + ", over the limit of " +
                            std::to_string(kMaxImageSide) + " a side and " + std::to_string(max_pixels) +
                            " pixels");
    if (!file.isComplete())
      throw Error(path, "EXR file is incomplete: it holds fewer pixels than its header claims");
    // Channels by layer: the name before the last dot, and the component after it.
    std::map<std::string, std::vector<std::pair<std::string, int>>> by_layer;
    std::vector<std::string> order;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      const std::string name = it.name();
      const std::size_t dot = name.rfind('.');
      const std::string layer = dot == std::string::npos ? "" : name.substr(0, dot);
      const int k = component_of(dot == std::string::npos ? name : name.substr(dot + 1));
      if (k < 0) continue;
      if (!by_layer.count(layer)) order.push_back(layer);
      by_layer[layer].push_back({name, k});
    }
    std::vector<ExrLayer> out;
    std::vector<std::vector<float>> planes;
    Imf::FrameBuffer fb;
    const std::size_t n = static_cast<std::size_t>(w * h);
    for (const std::string& layer : order)
      for (const auto& [channel, k] : by_layer[layer]) {
        planes.emplace_back(n, k == 3 ? 1.0f : 0.0f);
        char* base = reinterpret_cast<char*>(planes.back().data()) -
                     (dw.min.x + dw.min.y * w) * static_cast<long long>(sizeof(float));
        fb.insert(channel, Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * w));
      }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    std::size_t plane = 0;
    for (const std::string& layer : order) {
      ExrLayer l{layer, Image(static_cast<int>(w), static_cast<int>(h))};
      for (glm::vec4& p : l.image.pixels) p = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
      for (const auto& [channel, k] : by_layer[layer]) {
        const std::vector<float>& src = planes[plane++];
        for (std::size_t i = 0; i < n; ++i) l.image.pixels[i][k] = std::isfinite(src[i]) ? src[i] : 0.0f;
      }
      out.push_back(std::move(l));
    }
    return out;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    throw Error(path, "not a readable EXR file (" + msg.substr(0, msg.find('\n')) + ")");
  }
}

const ExrLayer* find_exr_layer(const std::vector<ExrLayer>& layers, const std::string& pass) {
  const std::string want = lower(pass);
  for (const ExrLayer& l : layers) {
    const std::string name = lower(l.name);
    if (name == want || (name.size() > want.size() &&
                         name.compare(name.size() - want.size() - 1, std::string::npos, "." + want) == 0))
      return &l;
  }
  return nullptr;
}

void write_exr_layers(const std::vector<std::pair<std::string, const Image*>>& layers,
                      const std::string& path) {
  if (layers.empty() || layers.front().second->empty())
    throw Error(path, "nothing to write: no layers", Error::Kind::internal);
  const int w = layers.front().second->width, h = layers.front().second->height;
  replace_file_atomically(path, [&](const std::string& temp) {
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    std::vector<std::vector<half>> planes;
    Imf::FrameBuffer fb;
    for (const auto& [name, image] : layers) {
      if (image->width != w || image->height != h)
        throw Error(path, "the layers of one EXR must have one size", Error::Kind::internal);
      for (int k = 0; k < 4; ++k) {
        const std::string channel = name + "." + "RGBA"[k];
        header.channels().insert(channel, Imf::Channel(Imf::HALF));
        planes.emplace_back(image->pixels.size());
        for (std::size_t i = 0; i < image->pixels.size(); ++i) planes.back()[i] = half(image->pixels[i][k]);
        fb.insert(channel, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(planes.back().data()), sizeof(half),
                                      sizeof(half) * w));
      }
    }
    try {
      Imf::OutputFile file(temp.c_str(), header);
      file.setFrameBuffer(fb);
      file.writePixels(h);
    } catch (const std::exception& e) {
      throw Error(path, std::string("cannot write EXR (") + e.what() + ")", Error::Kind::cannot_write);
    }
  });
}

}  // namespace airbrush
