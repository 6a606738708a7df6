// airbrush lines MESH (--eye X,Y,Z | --view-dir X,Y,Z) [--light X,Y,Z] [--crease DEG] [--json] [--edges]
//                [--search hierarchy|brute] [--repeat N]
//                [--strokes --size WxH [--ortho] [--fov DEG] [--margin M] [--target P] [--up U] [--kinds
//                LIST]
//                 [--crease-low DEG] [--min-length PX] [--hidden]]
#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/lines/extract_lines.h"
#include "airbrush/lines/line_hierarchy.h"
#include "cli_common.h"
#include "lines_strokes.h"

namespace airbrush::cli {
namespace {

template <class Options>
void add_stroke_options(CLI::App& cmd, Options& o) {
  cmd.add_flag("--strokes", o.strokes,
               "Print the visible strokes of the view as screen-space polylines (with --json: "
               "{\"strokes\": [{\"kind\", \"closed\", \"points\": [[x, y, depth, warm], ...]}]}), framed as "
               "render frames its image; --view-dir is then orthographic as with --ortho");
  cmd.add_option("--size", o.size, "--strokes: image size WxH")->capture_default_str();
  cmd.add_flag("--ortho", o.ortho, "--strokes: orthographic projection");
  cmd.add_option("--fov", o.fov, "--strokes: perspective field of view across the shorter side, degrees")
      ->check(CLI::Range(1.0f, 170.0f))
      ->capture_default_str();
  cmd.add_option("--margin", o.margin, "--strokes: room around the bounding sphere, fraction of its radius")
      ->check(CLI::Range(0.0f, 10.0f))
      ->capture_default_str();
  cmd.add_option("--target", o.target, "--strokes: the point looked at (default: the bounding box centre)");
  cmd.add_option("--up", o.up, "--strokes: the up direction (default 0,1,0)");
  cmd.add_option("--kinds", o.kinds,
                 "--strokes: kinds to find, comma-separated: contour (smooth), silhouette (polygonal), "
                 "boundary, nonmanifold, ridge, valley (dihedral creases), suggestive, curvature_ridge, "
                 "curvature_valley")
      ->capture_default_str();
  cmd.add_option("--crease-low", o.crease_low,
                 "--strokes: creases go on along edges of at least this angle once they reached --crease "
                 "(hysteresis; default: 0.7 x --crease)")
      ->check(CLI::Range(0.0f, 180.0f));
  cmd.add_option("--min-length", o.min_length, "--strokes: drop visible strokes shorter than this (pixels)")
      ->check(CLI::Range(0.0f, 1e6f))
      ->capture_default_str();
  cmd.add_option(
         "--suggestive-threshold", o.suggestive_threshold,
         "--strokes: suggestive contours where D_w kr / (n . v) times the bounding radius squared is at "
         "least this (faded in up to twice it)")
      ->check(CLI::Range(0.0f, 1e6f))
      ->capture_default_str();
  cmd.add_option("--curvature-threshold", o.curvature_threshold,
                 "--strokes: curvature lines start where |k| times the bounding radius reaches this")
      ->check(CLI::Range(0.0f, 1e6f))
      ->capture_default_str();
  cmd.add_option("--curvature-low", o.curvature_low,
                 "--strokes: ... and go on while it is at least this (default: 2/3 of --curvature-threshold)")
      ->check(CLI::Range(0.0f, 1e6f));
  cmd.add_flag("--hidden", o.hidden, "--strokes: also print the hidden parts (\"visible\": false)");
}

}  // namespace

void add_lines_command(CLI::App& app) {
  struct Options {
    std::string mesh, eye, view_dir, light, search = "hierarchy";
    float crease = 60.0f;
    bool json = false, edges = false, keep_orientation = false, serial = false;
    int repeat = 0;
    // --strokes
    bool strokes = false, ortho = false, hidden = false;
    std::string size = "1024x1280", target, up, kinds = "contour,boundary,nonmanifold,ridge,valley";
    float fov = 30.0f, margin = 0.15f, crease_low = -1.0f, min_length = 4.0f;
    float suggestive_threshold = 20.0f, curvature_threshold = 12.0f, curvature_low = -1.0f;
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
  cmd->add_option("--search", opt->search,
                  "How to find the lines: hierarchy (skips clusters of faces that all face one way) or brute "
                  "(tests every edge); the results are identical")
      ->check(CLI::IsMember({"hierarchy", "brute"}))
      ->capture_default_str();
  add_stroke_options(*cmd, *opt);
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

    if (opt->strokes) {
      StrokeRequest r;
      const auto [w, h] = parse_size(opt->size);
      r.width = w, r.height = h;
      r.camera.orthographic = opt->ortho || !opt->view_dir.empty();
      r.camera.fov_degrees = opt->fov;
      r.camera.margin = opt->margin;
      if (!opt->eye.empty()) r.camera.eye = view.eye;
      if (!opt->view_dir.empty()) r.camera.view_dir = view.view_dir;
      if (!opt->target.empty()) r.camera.target = parse_vec3(opt->target, "--target");
      if (!opt->up.empty()) r.camera.up = parse_vec3(opt->up, "--up");
      if (!opt->light.empty()) r.light = params.light;
      r.settings.kinds.fill(false);
      std::stringstream list(opt->kinds);
      for (std::string name; std::getline(list, name, ',');) {
        const auto kind = parse_stroke_kind(name);
        if (!kind) throw Error("--kinds", "unknown kind '" + printable_line(name) + "'");
        r.settings.kinds[static_cast<std::size_t>(*kind)] = true;
      }
      r.settings.crease_degrees = opt->crease;
      r.settings.crease_low_degrees = opt->crease_low >= 0.0f ? opt->crease_low : 0.7f * opt->crease;
      if (r.settings.crease_low_degrees > r.settings.crease_degrees)
        throw Error("--crease-low", "must not exceed --crease");
      r.settings.min_length_pixels = opt->min_length;
      r.settings.suggestive_threshold = opt->suggestive_threshold;
      r.settings.curvature_threshold = opt->curvature_threshold;
      r.settings.curvature_low_threshold =
          opt->curvature_low >= 0.0f ? opt->curvature_low : opt->curvature_threshold * 2.0f / 3.0f;
      if (r.settings.curvature_low_threshold > r.settings.curvature_threshold)
        throw Error("--curvature-low", "must not exceed --curvature-threshold");
      r.settings.keep_hidden = opt->hidden;
      const LineHierarchy hierarchy = opt->search == "brute" ? LineHierarchy() : LineHierarchy(t);
      nlohmann::json j = strokes_json(t, r, opt->search == "brute" ? nullptr : &hierarchy);
      j["triangles"] = t.face_count();
      j["edges"] = t.edge_count();
      if (opt->json) {
        print_json(j);
        return;
      }
      std::cout << opt->mesh << ": " << t.face_count() << " triangles, " << t.edge_count() << " edges\n"
                << strokes_summary(j);
      return;
    }
    const bool brute = opt->search == "brute";
    auto t0 = std::chrono::steady_clock::now();
    const LineHierarchy hierarchy = brute ? LineHierarchy() : LineHierarchy(t);
    const double build_ms = ms_since(t0);
    FeatureLines lines;
    LineScratch scratch;
    HierarchyScratch hierarchy_scratch;
    std::vector<ContourSegment> contour;
    ContourScratch contour_scratch;
    SearchStats stats{1.0, 1.0};
    auto extract = [&] {
      if (brute)
        extract_lines(t, view, params, lines, scratch);
      else
        hierarchy.extract(t, view, params, lines, hierarchy_scratch, &stats);
    };
    auto extract_contour = [&] {
      if (brute)
        extract_contours(t, view, contour, contour_scratch, opt->serial);
      else
        hierarchy.extract_contours(t, view, contour, hierarchy_scratch, opt->serial, &stats);
    };
    extract();
    extract_contour();
    std::vector<double> times, contour_times;
    for (int i = 0; i < opt->repeat; ++i) {
      t0 = std::chrono::steady_clock::now();
      extract();
      times.push_back(ms_since(t0));
      t0 = std::chrono::steady_clock::now();
      extract_contour();
      contour_times.push_back(ms_since(t0));
    }

    nlohmann::json j;
    j["triangles"] = t.face_count();
    j["edges"] = t.edge_count();
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      j[std::string(line_kind_name(static_cast<LineKind>(k)))] = lines.edges[k].size();
    j["contour_segments"] = contour.size();
    j["search"] = opt->search;
    j["faces_visited"] = stats.faces_visited;
    j["contour_faces_visited"] = stats.contour_faces_visited;
    if (!brute) {
      // The hierarchy hands a mesh it can skip little of (a noisy scan) to brute force: the same lines.
      j["search_used"] = stats.brute_force ? "brute" : "hierarchy";
      j["contour_search_used"] = stats.contour_brute_force ? "brute" : "hierarchy";
      j["hierarchy_build_ms"] = build_ms;
      j["hierarchy_bytes"] = hierarchy.memory_bytes();
      j["hierarchy_probe_faces_visited"] = hierarchy.probe_faces_visited();
    }
    if (opt->repeat > 0) {
      j["extract_ms_median"] = median(times);
      j["contour_ms_median"] = median(contour_times);
    }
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
    std::cout << "  contour_segments: " << contour.size() << "\n";
    std::cout << "  search: " << opt->search << " (faces visited " << stats.faces_visited
              << ", for the contour " << stats.contour_faces_visited << ")\n";
    if (opt->repeat > 0)
      std::cout << "  extract_ms_median: " << median(times)
                << ", contour_ms_median: " << median(contour_times) << "\n";
    if (opt->edges)
      for (std::size_t k = 0; k < kLineKindCount; ++k)
        for (const auto& e : lines.edges[k])
          std::cout << line_kind_name(static_cast<LineKind>(k)) << " " << e.x << " " << e.y << "\n";
  });
}

}  // namespace airbrush::cli
