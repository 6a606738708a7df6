#include "part_meshes.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

namespace airbrush::test {
namespace {

// A UV sphere's OBJ lines ("v" then "f", indices from `base` + 1), centred at (cx, 0, 0).
void sphere_lines(std::ostringstream& v, std::ostringstream& f, int bands, float cx, int& base) {
  const int segments = 2 * bands;
  const double pi = 3.14159265358979323846;
  v << "v " << cx << " 0 1\n";
  for (int i = 1; i < bands; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = pi * i / bands, ph = 2 * pi * j / segments;
      v << "v " << cx + std::sin(th) * std::cos(ph) << " " << std::sin(th) * std::sin(ph) << " "
        << std::cos(th) << "\n";
    }
  v << "v " << cx << " 0 -1\n";
  const auto ring = [&](int i, int j) { return base + 2 + (i - 1) * segments + (j % segments); };
  const int south = base + 2 + (bands - 1) * segments;
  for (int j = 0; j < segments; ++j)
    f << "f " << base + 1 << " " << ring(1, j) << " " << ring(1, j + 1) << "\n";
  for (int i = 1; i < bands - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      f << "f " << ring(i, j) << " " << ring(i + 1, j) << " " << ring(i + 1, j + 1) << "\n";
      f << "f " << ring(i, j) << " " << ring(i + 1, j + 1) << " " << ring(i, j + 1) << "\n";
    }
  for (int j = 0; j < segments; ++j)
    f << "f " << ring(bands - 1, j) << " " << south << " " << ring(bands - 1, j + 1) << "\n";
  base = south;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned v = bytes[i] << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                       (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

}  // namespace

std::string sphere_and_plane_obj(float plane_z, int bands) {
  std::ostringstream v, f, out;
  int base = 0;
  sphere_lines(v, f, bands, 0.0f, base);
  out << v.str() << "g sphere\n" << f.str();
  constexpr int kGrid = 40;
  std::ostringstream pv, pf;
  for (int a = 0; a <= kGrid; ++a)
    for (int b = 0; b <= kGrid; ++b)
      pv << "v " << -1.5 + 3.0 * a / kGrid << " " << -1.5 + 3.0 * b / kGrid << " " << plane_z << "\n";
  for (int a = 0; a < kGrid; ++a)
    for (int b = 0; b < kGrid; ++b) {
      const int i0 = base + 1 + a * (kGrid + 1) + b;
      pf << "f " << i0 << " " << i0 + kGrid + 1 << " " << i0 + kGrid + 2 << "\n";
      pf << "f " << i0 << " " << i0 + kGrid + 2 << " " << i0 + 1 << "\n";
    }
  out << pv.str() << "g plane\n" << pf.str();
  return out.str();
}

std::string two_spheres_obj(int bands) {
  std::ostringstream v1, f1, v2, f2;
  int base = 0;
  sphere_lines(v1, f1, bands, -1.5f, base);
  sphere_lines(v2, f2, bands, 1.5f, base);
  return v1.str() + v2.str() + "g left\nusemtl Red\n" + f1.str() + "g right\nusemtl Blue\n" + f2.str();
}

std::string instanced_cube_gltf() {
  const float p[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                         {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const std::uint16_t idx[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                 2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3};
  std::vector<std::uint8_t> buffer(sizeof p + sizeof idx);
  std::memcpy(buffer.data(), p, sizeof p);
  std::memcpy(buffer.data() + sizeof p, idx, sizeof idx);
  std::ostringstream j;
  j << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "Figure", "children": [1, 2]},
            {"name": "Left", "mesh": 0, "translation": [-2, 0, 0]},
            {"name": "Right", "mesh": 0, "translation": [2, 0, 0], "scale": [0.5, 0.5, 0.5]}],
  "meshes": [{"name": "Cube", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
  "materials": [{"name": "Skin"}],
  "buffers": [{"byteLength": )"
    << buffer.size() << R"(, "uri": "data:application/octet-stream;base64,)" << base64(buffer) << R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96}, {"buffer": 0, "byteOffset": 96, "byteLength": 72}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [-1, -1, -1], "max": [1, 1, 1]},
                {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}]})";
  return j.str();
}

}  // namespace airbrush::test
