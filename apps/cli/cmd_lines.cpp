// airbrush lines MESH (--eye X,Y,Z | --view-dir X,Y,Z) [--light X,Y,Z] [--crease DEG] [--json] [--edges]
//                [--repeat N]
#include <chrono>
#include <iostream>
#include <memory>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/lines/extract_lines.h"
#include "cli_common.h"

namespace airbrush::cli {

void add_lines_command(CLI::App& app) {
  struct Options {
    std::string mesh, eye, view_dir, light;
    float crease = 60.0f;
    bool json = false, edges = false, keep_orientation = false, serial = false;
    int repeat = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("lines", "Extract the feature lines of one view and print the count per kind");
  cmd->add_option("mesh", opt->mesh, "Mesh file or builtin:NAME")->required();
  auto* eye = cmd->add_option("--eye", opt->eye, "Perspective eye point X,Y,Z in mesh coordinates");
  auto* dir = cmd->add_option("--view-dir", opt->view_dir,
                              "Orthographic view direction X,Y,Z (where the viewer looks)");
  eye->excludes(dir);
  cmd->add_option("--light", opt->light, "Direction towards the light X,Y,Z (default: towards the eye)");
  cmd->add_option("--crease", opt->crease,
                  "Crease threshold in degrees between face normals (0 = every edge)")
      ->check(CLI::Range(0.0f, 180.0f))
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->add_flag("--edges", opt->edges, "Also print the edges of each kind as vertex index pairs");
  cmd->add_option("--repeat", opt->repeat, "Run the per-view extraction N times and report the median time")
      ->check(CLI::Range(1, 1000000));
  cmd->add_flag("--keep-orientation", opt->keep_orientation, "Do not re-orient faces consistently");
  cmd->add_flag("--serial", opt->serial, "Extract on one thread (the result is the same)");
  cmd->callback([opt] {
    if (opt->eye.empty() == opt->view_dir.empty())
      throw Error("lines", "give exactly one of --eye or --view-dir");
    const LoadedMesh loaded = load_topology(opt->mesh, {opt->keep_orientation});
    const MeshTopology& t = loaded.topology;

    View view;
    LineParams params;
    params.crease_degrees = opt->crease;
    params.serial = opt->serial;
    const Bounds b = compute_bounds(t.positions);
    if (!opt->eye.empty()) {
      view = View::perspective(parse_vec3(opt->eye, "--eye"));
      params.light = view.eye - b.center();
    } else {
      view = View::ortho(parse_vec3(opt->view_dir, "--view-dir"));
      if (glm::length(view.view_dir) == 0.0f) throw Error("--view-dir", "must not be zero");
      params.light = -view.view_dir;
    }
    if (!opt->light.empty()) params.light = parse_vec3(opt->light, "--light");
    if (glm::length(params.light) > 0.0f) params.light = glm::normalize(params.light);

    FeatureLines lines;
    LineScratch scratch;
    extract_lines(t, view, params, lines, scratch);
    std::vector<double> times;
    for (int i = 0; i < opt->repeat; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      extract_lines(t, view, params, lines, scratch);
      times.push_back(ms_since(t0));
    }

    nlohmann::json j;
    j["triangles"] = t.face_count();
    j["edges"] = t.edge_count();
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      j[std::string(line_kind_name(static_cast<LineKind>(k)))] = lines.edges[k].size();
    if (opt->repeat > 0) j["extract_ms_median"] = median(times);
    if (opt->edges) {
      nlohmann::json lists;
      for (std::size_t k = 0; k < kLineKindCount; ++k) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& e : lines.edges[k]) list.push_back({e.x, e.y});
        lists[std::string(line_kind_name(static_cast<LineKind>(k)))] = std::move(list);
      }
      j["edge_lists"] = std::move(lists);
    }
    if (opt->json) {
      print_json(j);
      return;
    }
    std::cout << opt->mesh << ": " << t.face_count() << " triangles, " << t.edge_count() << " edges\n";
    for (std::size_t k = 0; k < kLineKindCount; ++k) {
      const std::string name(line_kind_name(static_cast<LineKind>(k)));
      std::cout << "  " << name << ": " << lines.edges[k].size() << "\n";
    }
    if (opt->repeat > 0) std::cout << "  extract_ms_median: " << median(times) << "\n";
    if (opt->edges)
      for (std::size_t k = 0; k < kLineKindCount; ++k)
        for (const auto& e : lines.edges[k])
          std::cout << line_kind_name(static_cast<LineKind>(k)) << " " << e.x << " " << e.y << "\n";
  });
}

}  // namespace airbrush::cli
