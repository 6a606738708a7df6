// airbrush info MESH [--json] [--keep-orientation]
#include <iostream>
#include <memory>

#include "airbrush/geometry/mesh.h"
#include "cli_common.h"
#include "mesh_options.h"

namespace airbrush::cli {

void add_info_command(CLI::App& app) {
  struct Options {
    MeshOptions mesh;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print a mesh's size, topology and parts: triangles, vertices, edges, components, parts");
  add_mesh_options(*cmd, opt->mesh, false);
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    const auto mesh = load_mesh(opt->mesh);
    const MeshTopology& t = mesh->topology();
    const nlohmann::json j = mesh_info(t, mesh->name(), mesh->load_ms(), mesh->topology_ms());
    if (opt->json) return print_json(j);
    std::cout << mesh->name() << "\n";
    for (const char* key : {"triangles", "vertices", "edges", "boundary_edges", "nonmanifold_edges",
                            "components", "closed_components", "dropped_faces", "flipped_faces",
                            "inconsistent_edges", "nonorientable_components"})
      std::cout << "  " << key << ": " << j[key] << "\n";
    const Bounds b = compute_bounds(t.positions);
    std::cout << "  bounds: [" << b.min.x << ", " << b.min.y << ", " << b.min.z << "] .. [" << b.max.x << ", "
              << b.max.y << ", " << b.max.z << "]\n";
    std::cout << "  load: " << mesh->load_ms() << " ms, topology: " << mesh->topology_ms() << " ms\n";
    std::cout << "  parts: " << j["parts"].size() << "\n";
    for (const auto& p : j["parts"]) {
      std::cout << "    " << p["name"].get<std::string>();
      if (!p["material"].get<std::string>().empty())
        std::cout << " [" << p["material"].get<std::string>() << "]";
      std::cout << ": " << p["triangles"] << " triangles, " << p["vertices"] << " vertices"
                << (p["closed"].get<bool>() ? ", closed" : "") << "\n";
    }
  });
}

}  // namespace airbrush::cli
