// Mesh file parsing, every format and gzip: the first byte picks the format the bytes are read as, the rest
// is the file. Parsing only, so that each input is fast; what a mesh becomes (topology, curvature, lines) is
// fuzz_mesh_lines', over small meshes made from the bytes.
#include <cstdint>
#include <string>

#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const names[] = {"f.obj",  "f.ply", "f.off",    "f.stl",
                                      "f.gltf", "f.glb", "f.ply.gz", "f.obj.gz"};
  if (size < 1) return 0;
  const std::string name = names[data[0] % 8];
  try {
    airbrush::load_mesh_from_memory(std::string(reinterpret_cast<const char*>(data + 1), size - 1), name);
  } catch (const airbrush::Error&) {
  }
  return 0;
}
