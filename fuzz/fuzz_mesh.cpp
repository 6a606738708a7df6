// Mesh loading, every format and gzip: the first byte picks the format the bytes are read as, the rest is the
// file. A mesh that loads also goes through the topology build and one view of line extraction.
#include <cstdint>
#include <string>

#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/lines/extract_lines.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const names[] = {"f.obj",  "f.ply", "f.off",    "f.stl",
                                      "f.gltf", "f.glb", "f.ply.gz", "f.obj.gz"};
  if (size < 1) return 0;
  const std::string name = names[data[0] % 8];
  try {
    const airbrush::Mesh mesh =
        airbrush::load_mesh_from_memory(std::string(reinterpret_cast<const char*>(data + 1), size - 1), name);
    if (mesh.triangles.size() > 100000) return 0;  // valid but slow: not what this target looks for
    const airbrush::MeshTopology t = airbrush::build_topology(mesh);
    airbrush::LineParams params;
    params.serial = true;
    airbrush::extract_lines(t, airbrush::View::perspective({1, 2, 3}), params);
  } catch (const airbrush::Error&) {
  }
  return 0;
}
