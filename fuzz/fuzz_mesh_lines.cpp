// What a mesh becomes, over small meshes made straight from the bytes (no parsing, so each input is fast and
// the fuzzer explores shapes, not syntax): the topology build (welding, orientation, non-manifold edges),
// curvature and one view of line extraction. Byte 0: vertex count (3 to 66); then 3 bytes a vertex (a
// coarse grid, so that coincident and collinear vertices are common); the rest, 3 bytes a triangle.
#include <cstdint>

#include "airbrush/core/error.h"
#include "airbrush/geometry/curvature.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/lines/extract_lines.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::size_t vertices = 3 + data[0] % 64;
  if (size < 1 + 3 * vertices) return 0;
  airbrush::Mesh mesh;
  for (std::size_t v = 0; v < vertices; ++v) {
    const std::uint8_t* p = data + 1 + 3 * v;
    mesh.positions.push_back({(p[0] % 16) * 0.25f, (p[1] % 16) * 0.25f, (p[2] % 16) * 0.25f});
  }
  for (std::size_t at = 1 + 3 * vertices; at + 3 <= size; at += 3)
    mesh.triangles.push_back({data[at] % vertices, data[at + 1] % vertices, data[at + 2] % vertices});
  try {
    const airbrush::MeshTopology t = airbrush::build_topology(mesh);
    airbrush::estimate_curvature(t);
    airbrush::LineParams params;
    params.serial = true;
    airbrush::extract_lines(t, airbrush::View::perspective({1, 2, 3}), params);
    airbrush::extract_lines(t, airbrush::View::ortho({0, 0, -1}), params);
  } catch (const airbrush::Error&) {
  }
  return 0;
}
