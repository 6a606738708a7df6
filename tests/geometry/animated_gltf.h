// Small animated glTF files written by the tests: a skinned strip that bends at a joint and a quad lifted by
// a morph target, each in a folder of the test's.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace airbrush::test {

// A glTF buffer built up accessor by accessor, written as a data URI.
struct GltfBuffer {
  std::string bytes;
  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array();

  // Appends `data` (`count` elements of `type`, components `component`) as its own view and accessor.
  template <class T>
  int add(const std::vector<T>& data, int component, const char* type, std::size_t count,
          nlohmann::json extra = nlohmann::json::object()) {
    while (bytes.size() % 4) bytes.push_back('\0');
    const std::size_t offset = bytes.size();
    bytes.append(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(T));
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(T)}});
    extra["bufferView"] = views.size() - 1;
    extra["componentType"] = component;
    extra["type"] = type;
    extra["count"] = count;
    accessors.push_back(extra);
    return static_cast<int>(accessors.size()) - 1;
  }
  std::string uri() const {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out = "data:application/octet-stream;base64,";
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
      const std::uint32_t n = std::uint32_t(std::uint8_t(bytes[i])) << 16 |
                              (i + 1 < bytes.size() ? std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 : 0u) |
                              (i + 2 < bytes.size() ? std::uint32_t(std::uint8_t(bytes[i + 2])) : 0u);
      out += digits[n >> 18 & 63];
      out += digits[n >> 12 & 63];
      out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
      out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
  }
};

inline constexpr int kFloat = 5126, kUshort = 5123, kUbyte = 5121;

// A strip of two quads up the y axis (x from -0.5 to 0.5, y 0, 1, 2), skinned to two joints: the root at
// the origin and its child at y = 1, which turns 90 degrees about z over one second. The bottom row follows
// the root, the top the child, the middle half and half.
inline std::filesystem::path skinned_strip(const std::filesystem::path& dir) {
  GltfBuffer b;
  const std::vector<float> positions = {-0.5f, 0, 0, 0.5f,  0, 0, -0.5f, 1, 0,
                                        0.5f,  1, 0, -0.5f, 2, 0, 0.5f,  2, 0};
  const std::vector<std::uint16_t> indices = {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4};
  const std::vector<std::uint8_t> joints = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0,
                                            0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const std::vector<float> weights = {1,    0,    0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0,
                                      0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1,    0,    0, 0};
  const std::vector<float> inverse_binds = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,
                                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
  const float s = std::sqrt(0.5f);
  const std::vector<float> times = {0.0f, 1.0f}, rotations = {0, 0, 0, 1, 0, 0, s, s};
  const int pos = b.add(positions, kFloat, "VEC3", 6, {{"min", {-0.5, 0, 0}}, {"max", {0.5, 2, 0}}});
  const int idx = b.add(indices, kUshort, "SCALAR", 12);
  const int jnt = b.add(joints, kUbyte, "VEC4", 6);
  const int wgt = b.add(weights, kFloat, "VEC4", 6);
  const int ibm = b.add(inverse_binds, kFloat, "MAT4", 2);
  const int in = b.add(times, kFloat, "SCALAR", 2, {{"min", {0.0}}, {"max", {1.0}}});
  const int out = b.add(rotations, kFloat, "VEC4", 2);
  const nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0, 1}}}}},
      {"nodes",
       {{{"name", "strip"}, {"mesh", 0}, {"skin", 0}},
        {{"name", "root"}, {"children", {2}}},
        {{"name", "elbow"}, {"translation", {0, 1, 0}}}}},
      {"meshes",
       {{{"name", "strip"},
         {"primitives",
          {{{"attributes", {{"POSITION", pos}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}}},
            {"indices", idx}}}}}}},
      {"skins", {{{"joints", {1, 2}}, {"inverseBindMatrices", ibm}}}},
      {"animations",
       {{{"name", "bend"},
         {"samplers", {{{"input", in}, {"output", out}, {"interpolation", "LINEAR"}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}}}},
      {"buffers", {{{"byteLength", b.bytes.size()}, {"uri", b.uri()}}}},
      {"bufferViews", b.views},
      {"accessors", b.accessors}};
  const auto path = dir / "strip.gltf";
  std::ofstream(path) << gltf.dump();
  return path;
}

// One quad whose morph target lifts it by 1 in z, its weight going 0 to 1 over two seconds.
inline std::filesystem::path morphing_quad(const std::filesystem::path& dir) {
  GltfBuffer b;
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::vector<float> lift = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::vector<std::uint16_t> indices = {0, 1, 2, 0, 2, 3};
  const std::vector<float> times = {0.0f, 2.0f}, values = {0.0f, 1.0f};
  const int pos = b.add(positions, kFloat, "VEC3", 4, {{"min", {0, 0, 0}}, {"max", {1, 1, 0}}});
  const int up = b.add(lift, kFloat, "VEC3", 4, {{"min", {0, 0, 1}}, {"max", {0, 0, 1}}});
  const int idx = b.add(indices, kUshort, "SCALAR", 6);
  const int in = b.add(times, kFloat, "SCALAR", 2, {{"min", {0.0}}, {"max", {2.0}}});
  const int out = b.add(values, kFloat, "SCALAR", 2);
  const nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"name", "quad"}, {"mesh", 0}}}},
      {"meshes",
       {{{"name", "quad"},
         {"weights", {0.0}},
         {"primitives",
          {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"targets", {{{"POSITION", up}}}}}}}}}},
      {"animations",
       {{{"samplers", {{{"input", in}, {"output", out}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}}},
      {"buffers", {{{"byteLength", b.bytes.size()}, {"uri", b.uri()}}}},
      {"bufferViews", b.views},
      {"accessors", b.accessors}};
  const auto path = dir / "quad.gltf";
  std::ofstream(path) << gltf.dump();
  return path;
}

}  // namespace airbrush::test
