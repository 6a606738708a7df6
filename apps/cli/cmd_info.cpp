// airbrush info MESH [--json] [--keep-orientation]
#include <iostream>
#include <memory>

#include "airbrush/geometry/mesh.h"
#include "cli_common.h"

namespace airbrush::cli {

void add_info_command(CLI::App& app) {
  struct Options {
    std::string mesh;
    bool json = false;
    bool keep_orientation = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("info", "Print a mesh's size and topology: triangles, vertices, edges, components");
  cmd->add_option("mesh", opt->mesh,
                  "Mesh file (OBJ, PLY, OFF, STL, glTF/GLB, optionally .gz) or builtin:NAME")
      ->required();
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->add_flag("--keep-orientation", opt->keep_orientation, "Do not re-orient faces consistently");
  cmd->callback([opt] {
    const LoadedMesh loaded = load_topology(opt->mesh, {opt->keep_orientation});
    const Bounds b = compute_bounds(loaded.topology.positions);
    nlohmann::json j = mesh_info(loaded.topology, opt->mesh, loaded.load_ms, loaded.topology_ms);
    if (opt->json) {
      print_json(j);
      return;
    }
    std::cout << opt->mesh << "\n";
    for (const char* key : {"triangles", "vertices", "edges", "boundary_edges", "nonmanifold_edges",
                            "components", "closed_components", "dropped_faces", "flipped_faces",
                            "inconsistent_edges", "nonorientable_components"})
      std::cout << "  " << key << ": " << j[key] << "\n";
    std::cout << "  bounds: [" << b.min.x << ", " << b.min.y << ", " << b.min.z << "] .. [" << b.max.x << ", "
              << b.max.y << ", " << b.max.z << "]\n";
    std::cout << "  load: " << loaded.load_ms << " ms, topology: " << loaded.topology_ms << " ms\n";
  });
}

}  // namespace airbrush::cli
