#include "airbrush/geometry/procedural.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "airbrush/core/error.h"

namespace airbrush {

Mesh make_sphere(int bands) {
  bands = std::max(bands, 2);
  const int segments = 2 * bands;
  Mesh mesh;
  mesh.positions.push_back({0.0f, 1.0f, 0.0f});
  for (int i = 1; i < bands; ++i) {
    const double theta = std::numbers::pi * i / bands;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / segments;
      mesh.positions.push_back({static_cast<float>(std::sin(theta) * std::sin(phi)),
                                static_cast<float>(std::cos(theta)),
                                static_cast<float>(std::sin(theta) * std::cos(phi))});
    }
  }
  mesh.positions.push_back({0.0f, -1.0f, 0.0f});
  const auto south = static_cast<std::uint32_t>(mesh.positions.size() - 1);
  auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * segments + (j % segments));
  };
  for (int j = 0; j < segments; ++j) mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < bands; ++i)
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j)
    mesh.triangles.push_back({ring(bands - 1, j), south, ring(bands - 1, j + 1)});
  mesh.source = "builtin:sphere";
  return mesh;
}

Mesh make_cube() {
  Mesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.positions.push_back({(i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 4) ? 1.0f : -1.0f});
  // Two triangles a face, counter-clockwise seen from outside.
  const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  mesh.source = "builtin:cube";
  return mesh;
}

Mesh make_torus(float major_radius, float minor_radius, int segments, int sides) {
  segments = std::max(segments, 3);
  sides = std::max(sides, 3);
  Mesh mesh;
  for (int i = 0; i < segments; ++i) {
    const double u = 2.0 * std::numbers::pi * i / segments;
    for (int j = 0; j < sides; ++j) {
      const double v = 2.0 * std::numbers::pi * j / sides;
      const double r = major_radius + minor_radius * std::cos(v);
      mesh.positions.push_back({static_cast<float>(r * std::cos(u)),
                                static_cast<float>(minor_radius * std::sin(v)),
                                static_cast<float>(r * std::sin(u))});
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % segments) * sides + (j % sides)); };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  mesh.source = "builtin:torus";
  return mesh;
}

Mesh make_builtin(const std::string& spec) {
  std::string name = spec.substr(std::string("builtin:").size());
  int res = -1;
  if (auto colon = name.find(':'); colon != std::string::npos) {
    const std::string digits = name.substr(colon + 1);
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), res);
    if (ec != std::errc() || ptr != digits.data() + digits.size() || res < 2 || res > 4096)
      throw Error(spec, "resolution must be a whole number from 2 to 4096");
    name = name.substr(0, colon);
  }
  Mesh mesh;
  if (name == "sphere") {
    mesh = make_sphere(res > 0 ? res : 64);
  } else if (name == "cube") {
    mesh = make_cube();
  } else if (name == "torus") {
    const int sides = res > 0 ? std::max(res, 3) : 32;
    mesh = make_torus(1.0f, 0.35f, 2 * sides, sides);
  } else if (name == "head") {
    if (res > 0 && res < 24) throw Error(spec, "the head needs a resolution of at least 24");
    mesh = make_head(res > 0 ? res : 88);
  } else {
    throw Error(spec,
                "unknown builtin shape (try builtin:head, builtin:sphere, builtin:cube or builtin:torus)");
  }
  mesh.source = spec;
  return mesh;
}

}  // namespace airbrush
