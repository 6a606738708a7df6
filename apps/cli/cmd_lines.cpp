// airbrush lines [MESH] [view options, as render's] [--look LOOK] [--crease DEG] [--json] [--edges]
//                [--search hierarchy|brute] [--repeat N]
//                [--strokes [--kinds LIST] [--crease-low DEG] [--min-length PX] [--suggestive-threshold T]
//                 [--curvature-threshold T] [--curvature-low T] [--hidden]
//                 [--turntable N | --camera-path PATH.json [--fps N] | --sequence 'GLOB' | --animate]
//                 [--frames A:B]
//                 [--coherence]]
// The view is framed exactly as `render` frames it (the same options, defaults and checks), and the line
// settings are the look's unless an option says otherwise.
#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include "airbrush/core/error.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/stroke_coherence.h"
#include "airbrush/lines/stroke_tracking.h"
#include "airbrush/look/look.h"
#include "airbrush/look/look_strokes.h"
#include "airbrush/look/part_looks.h"
#include "cli_common.h"
#include "lines_strokes.h"
#include "mesh_options.h"
#include "progress.h"
#include "sequence_options.h"
#include "view_options.h"

namespace airbrush::cli {
namespace {

struct LinesOptions {
  MeshOptions mesh;
  std::string look, search = "hierarchy";
  ViewOptions view;
  bool json = false, edges = false, serial = false;
  int repeat = 0;
  // The line settings: the default look's unless given (LinesCommand::given tells).
  float crease = 0.0f, crease_low = 0.0f, min_length = 0.0f, suggestive_threshold = 0.0f,
        curvature_threshold = 0.0f, curvature_low = 0.0f;
  std::string kinds;
  bool strokes = false, hidden = false, coherence = false;
  SequenceOptions sequence;
};

/// The kinds `settings` finds, as --kinds lists them.
std::string kind_list(const StrokeSettings& settings) {
  std::string list;
  for (std::size_t k = 0; k < kStrokeKindCount; ++k)
    if (settings.kinds[k]) list += (list.empty() ? "" : ",") + std::string(stroke_kind_name(StrokeKind(k)));
  return list;
}

void add_line_settings(CLI::App& cmd, LinesOptions& o) {
  const Look look = default_look();
  const StrokeSettings s = stroke_settings(look);
  o.crease = s.crease_degrees, o.crease_low = s.crease_low_degrees, o.min_length = s.min_length_pixels;
  o.suggestive_threshold = s.suggestive_threshold, o.curvature_threshold = s.curvature_threshold;
  o.curvature_low = s.curvature_low_threshold, o.kinds = kind_list(s);
  cmd.add_option("--look", o.look, "Take the line settings from this look (default: the default look)");
  cmd.add_option("--crease", o.crease,
                 "Crease threshold in degrees between face normals (0 = every edge; default: the look's)")
      ->capture_default_str();
  cmd.add_flag("--strokes", o.strokes,
               "Print the visible strokes of the view as screen-space polylines (with --json: "
               "{\"strokes\": [{\"kind\", \"closed\", \"points\": [[x, y, depth, warm], ...]}]}), the "
               "strokes `render` draws for the same options");
  add_defaulted(cmd, "--kinds", o.kinds,
                "--strokes: kinds to find, comma-separated: contour (smooth), silhouette (polygonal), "
                "boundary, nonmanifold, ridge, valley (dihedral creases), suggestive, curvature_ridge, "
                "curvature_valley (default: the look's)");
  // The stroke thresholds, each defaulting to the look's.
  const struct {
    const char* name;
    float* value;
    const char* help;
  } thresholds[] = {
      {"--crease-low", &o.crease_low,
       "--strokes: creases go on along edges of at least this angle once they reached --crease (hysteresis; "
       "default: the look's, at most --crease)"},
      {"--min-length", &o.min_length, "--strokes: drop visible strokes shorter than this (pixels)"},
      {"--suggestive-threshold", &o.suggestive_threshold,
       "--strokes: suggestive contours where D_w kr / (n . v) times the bounding radius squared is at least "
       "this (faded in up to twice it)"},
      {"--curvature-threshold", &o.curvature_threshold,
       "--strokes: curvature lines start where |k| times the bounding radius reaches this"},
      {"--curvature-low", &o.curvature_low,
       "--strokes: ... and go on while it is at least this (default: the look's, at most "
       "--curvature-threshold)"},
  };
  for (const auto& t : thresholds) add_defaulted(cmd, t.name, *t.value, t.help);
  cmd.add_flag("--hidden", o.hidden, "--strokes: also print the hidden parts (\"visible\": false)");
}

/// Stroke settings (a look's) with the options given on the command line over them.
StrokeSettings with_options(StrokeSettings s, const LinesOptions& o, const CLI::App& cmd) {
  const auto given = [&](const char* option) { return cmd.count(option) > 0; };
  const auto range = [](float value, float lo, float hi, const char* key) {
    if (!(value >= lo && value <= hi))
      throw Error::in_field(key,
                            "must be from " + std::to_string(int(lo)) + " to " + std::to_string(int(hi)));
    return value;
  };
  if (given("--crease")) s.crease_degrees = range(o.crease, 0.0f, 180.0f, "crease");
  s.crease_low_degrees = given("--crease-low") ? range(o.crease_low, 0.0f, 180.0f, "crease_low")
                                               : std::min(s.crease_low_degrees, s.crease_degrees);
  if (s.crease_low_degrees > s.crease_degrees)
    throw Error::in_field("crease_low", "must not exceed --crease");
  if (given("--min-length")) s.min_length_pixels = range(o.min_length, 0.0f, 1e6f, "min_length");
  if (given("--suggestive-threshold"))
    s.suggestive_threshold = range(o.suggestive_threshold, 0.0f, 1e6f, "suggestive_threshold");
  if (given("--curvature-threshold"))
    s.curvature_threshold = range(o.curvature_threshold, 0.0f, 1e6f, "curvature_threshold");
  s.curvature_low_threshold = given("--curvature-low")
                                  ? range(o.curvature_low, 0.0f, 1e6f, "curvature_low")
                                  : std::min(s.curvature_low_threshold, s.curvature_threshold);
  if (s.curvature_low_threshold > s.curvature_threshold)
    throw Error::in_field("curvature_low", "must not exceed --curvature-threshold");
  if (given("--kinds")) {
    s.kinds.fill(false);
    std::stringstream list(o.kinds);
    for (std::string name; std::getline(list, name, ',');) {
      const auto kind = parse_stroke_kind(name);
      if (!kind) throw Error::in_field("kinds", "unknown kind '" + printable_line(name) + "'");
      s.kinds[static_cast<std::size_t>(*kind)] = true;
    }
  }
  s.keep_hidden = o.hidden;
  return s;
}

/// The feature edges of the view, counted (and listed with --edges), timed with --repeat.
nlohmann::json edges_json(const MeshData& mesh, const Camera& cam, const LineParams& params,
                          const LinesOptions& o) {
  const MeshTopology& t = mesh.topology();
  const SearchMethod method = kSearchMethodNames.parse(o.search, "--search");
  auto t0 = std::chrono::steady_clock::now();
  const LineSearch search = mesh.search(method);
  const double build_ms = ms_since(t0);
  FeatureLines lines;
  HierarchyScratch scratch;
  std::vector<ContourSegment> contour;
  SearchStats stats;
  const View view = cam.line_view();
  search.lines(view, params, lines, scratch, &stats);
  search.contours(view, contour, scratch, o.serial, &stats);
  std::vector<double> times, contour_times;
  for (int i = 0; i < o.repeat; ++i) {
    t0 = std::chrono::steady_clock::now();
    search.lines(view, params, lines, scratch);
    times.push_back(ms_since(t0));
    t0 = std::chrono::steady_clock::now();
    search.contours(view, contour, scratch, o.serial);
    contour_times.push_back(ms_since(t0));
  }
  nlohmann::json j = {{"triangles", t.face_count()},
                      {"edges", t.edge_count()},
                      {"projection", cam.orthographic ? "orthographic" : "perspective"}};
  for (std::size_t k = 0; k < kLineKindCount; ++k)
    j[std::string(line_kind_name(static_cast<LineKind>(k)))] = lines.edges[k].size();
  j["contour_segments"] = contour.size();
  j["search"] = o.search;
  j["faces_visited"] = stats.faces_visited;
  j["contour_faces_visited"] = stats.contour_faces_visited;
  if (const LineHierarchy* h = search.hierarchy()) {
    // The hierarchy hands a mesh it can skip little of (a noisy scan) to brute force: the same lines.
    j["search_used"] = stats.brute_force ? "brute" : "hierarchy";
    j["contour_search_used"] = stats.contour_brute_force ? "brute" : "hierarchy";
    j["hierarchy_build_ms"] = build_ms;
    j["hierarchy_bytes"] = h->memory_bytes();
    j["hierarchy_probe_faces_visited"] = h->probe_faces_visited();
  }
  if (o.repeat > 0) j["extract_ms_median"] = median(times), j["contour_ms_median"] = median(contour_times);
  // Each edge's part (no edge joins two parts): counted per part, and with --edges listed beside the edges
  // as indices into part_names.
  nlohmann::json names = nlohmann::json::array(), per_part = nlohmann::json::object();
  for (const MeshPart& p : t.parts) names.push_back(p.name);
  for (std::size_t k = 0; k < kLineKindCount; ++k) {
    const std::string kind(line_kind_name(static_cast<LineKind>(k)));
    std::vector<std::size_t> counts(t.parts.size(), 0);
    for (const auto& e : lines.edges[k]) ++counts[t.part_of_vertex(e.x)];
    for (std::size_t p = 0; p < counts.size(); ++p)
      if (counts[p] > 0) per_part[t.parts[p].name][kind] = counts[p];
  }
  j["part_names"] = std::move(names);
  j["parts"] = std::move(per_part);
  if (o.edges) {
    nlohmann::json lists, parts;
    for (std::size_t k = 0; k < kLineKindCount; ++k) {
      nlohmann::json list = nlohmann::json::array(), part_of = nlohmann::json::array();
      for (const auto& e : lines.edges[k])
        list.push_back({e.x, e.y}), part_of.push_back(t.part_of_vertex(e.x));
      const std::string kind(line_kind_name(static_cast<LineKind>(k)));
      lists[kind] = std::move(list);
      parts[kind] = std::move(part_of);
    }
    j["edge_lists"] = std::move(lists);
    j["edge_parts"] = std::move(parts);
  }
  return j;
}

/// edges_json's result for people.
void print_edges(const std::string& mesh, const nlohmann::json& j, bool with_edges) {
  std::cout << mesh << ": " << j["triangles"] << " triangles, " << j["edges"] << " edges ("
            << j["projection"].get<std::string>() << ")\n";
  for (std::size_t k = 0; k < kLineKindCount; ++k) {
    const std::string name(line_kind_name(static_cast<LineKind>(k)));
    std::cout << "  " << name << ": " << j[name] << "\n";
  }
  if (j["part_names"].size() > 1)
    for (const auto& [part, counts] : j["parts"].items()) {
      std::cout << "  part " << part << ":";
      for (const auto& [kind, n] : counts.items()) std::cout << " " << kind << " " << n;
      std::cout << "\n";
    }
  std::cout << "  contour_segments: " << j["contour_segments"] << "\n";
  std::cout << "  search: " << j["search"].get<std::string>() << " (faces visited " << j["faces_visited"]
            << ", for the contour " << j["contour_faces_visited"] << ")\n";
  if (j.contains("extract_ms_median"))
    std::cout << "  extract_ms_median: " << j["extract_ms_median"]
              << ", contour_ms_median: " << j["contour_ms_median"] << "\n";
  if (with_edges)
    for (const auto& [kind, list] : j["edge_lists"].items())
      for (const auto& e : list) std::cout << kind << " " << e[0] << " " << e[1] << "\n";
}

/// The settings of each part's strokes (find_figure_strokes' settings and settings_of_part) with the
/// options over them.
struct FigureStrokeSettings {
  std::vector<StrokeSettings> settings;
  std::vector<std::uint32_t> settings_of_part;
};
FigureStrokeSettings figure_settings(const ShownFigure& figure, const LinesOptions& o, const CLI::App& cmd,
                                     bool surface_points) {
  FigureStrokeSettings f;
  f.settings = figure.stroke_settings(f.settings_of_part);
  for (StrokeSettings& s : f.settings) s = with_options(s, o, cmd), s.surface_points = surface_points;
  return f;
}

/// lines --strokes over a sequence: each frame's strokes found afresh and tracked (an id per stroke, u per
/// point), printed a frame a line (--json: one object each), or with --coherence only how steady they are,
/// tracked and with u reset every frame.
void run_stroke_sequence(const LinesOptions& o, const CLI::App& cmd, const FrameSequence& seq,
                         const ViewRequest& request, const Look& look) {
  const SearchMethod method = kSearchMethodNames.parse(o.search, "--search");
  const glm::vec3 light_eye = request.light.value_or(glm::normalize(look.light));
  // The mesh moves: a mesh sequence or a glTF animation, each frame a mesh of the first's topology.
  const bool meshes = !seq.sequence.empty() || seq.animation;
  const auto figure_at = [&](int i) {
    if (seq.animation) return shown_figure(posed_mesh(*seq.animation, double(i) / seq.fps, o.mesh), look);
    MeshOptions options = o.mesh;
    if (!seq.sequence.empty()) options.meshes = {seq.sequence[std::size_t(i)]};
    return shown_figure(load_mesh(options), look);
  };
  const auto file_of = [&](int i) {
    return seq.sequence.empty() ? o.mesh.meshes.front() : seq.sequence[std::size_t(i)];
  };
  const ShownFigure first = figure_at(0);
  warn_unmatched_rules(o.look, look, first.unmatched, first.mesh->name());
  const FrameBounds bounds = first.mesh->frame_bounds();
  StrokeTracker tracker(
      TrackingSettings{3.0f, look.strokes.persist_frames, stroke_settings(look).depth_tolerance});
  ViewStrokeScratch scratch;  // its depth raster: the frame's, which persisting strokes are tested against
  CoherenceMeter tracked, reset;
  std::uint32_t reset_ids = 1;
  Progress progress(o.coherence ? "coherence" : "strokes", seq.frames.count());
  for (int i = seq.frames.first; i <= seq.frames.last; ++i) {
    const ShownFigure frame = meshes && i > 0 ? figure_at(i) : first;
    const MeshData& mesh = *frame.mesh;
    if (meshes && i > 0) {
      const MeshTopology &a = first.mesh->topology(), &b = mesh.topology();
      check_same_topology(a.vertex_count(), a.triangles, file_of(0), b.vertex_count(), b.triangles,
                          file_of(i));
    }
    const Camera cam = seq.camera(i, request, bounds);
    const FigureStrokeSettings f = figure_settings(frame, o, cmd, meshes);
    StrokeStats stats;
    std::vector<Stroke> strokes =
        find_strokes(mesh, cam, light_eye, f.settings, f.settings_of_part, method, stats, &scratch);
    const std::vector<glm::vec3>* positions = meshes ? &mesh.topology().positions : nullptr;
    if (o.coherence) {
      std::vector<Stroke> fresh = strokes;
      number_strokes(fresh, reset_ids);
      reset.add(fresh, cam, positions);
    }
    tracker.track(strokes, cam, positions, &scratch.depth);
    const TrackingStats& t = tracker.stats();
    if (o.coherence) {
      tracked.add(strokes, cam, positions);
    } else if (o.json) {
      nlohmann::json j = strokes_json(mesh, cam, strokes, stats);
      j["frame"] = i;
      j["tracking"] = {
          {"kept", t.kept}, {"split", t.inherited}, {"new", t.fresh}, {"persisting", t.persisted}};
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "frame " << i << ": " << t.strokes << " strokes (" << t.kept << " kept, " << t.inherited
                << " split off, " << t.fresh << " new)\n";
    }
    progress.step();
  }
  if (!o.coherence) return std::cout.flush(), void();
  const auto measures = [](const CoherenceMeter& m) {
    return nlohmann::json{{"pop", m.pop()}, {"drift_pixels", m.drift()}};
  };
  const nlohmann::json j = {{"frames", seq.frames.count()}, {"steps", tracked.steps()},
                            {"width", request.width},       {"height", request.height},
                            {"tracked", measures(tracked)}, {"reset", measures(reset)}};
  if (o.json) return print_json(j);
  std::printf(
      "%s: %d frames at %dx%d\n  tracked: pop %.2f%%, drift %.3f px\n  u reset every frame: pop %.2f%%, "
      "drift %.3f px\n",
      first.mesh->name().c_str(), seq.frames.count(), request.width, request.height, 100.0 * tracked.pop(),
      tracked.drift(), 100.0 * reset.pop(), reset.drift());
}

void run_lines(const LinesOptions& o, const CLI::App& cmd) {
  const ViewRequest request = view_request(o.view);
  const FrameSequence seq = check_frame_sequence(o.sequence, request, o.mesh);
  if (seq.sequence_length() > 0 && !o.strokes)
    throw Error::in_field("turntable", "a sequence is for --strokes (strokes tracked from frame to frame)");
  if (o.coherence && seq.sequence_length() < 2)
    throw Error::in_field("coherence", "measures a sequence: give --turntable, --camera-path or --sequence");
  const Look look = o.look.empty() ? default_look() : load_look(o.look);
  const StrokeSettings settings = with_options(stroke_settings(look), o, cmd);
  if (seq.sequence_length() > 0) return run_stroke_sequence(o, cmd, seq, request, look);
  // The parts the look shows, each with its own settings, as render draws them.
  const ShownFigure figure = shown_figure(load_mesh(o.mesh), look);
  warn_unmatched_rules(o.look, look, figure.unmatched, figure.mesh->name());
  const MeshData& mesh = *figure.mesh;
  const Camera cam = frame_view(request, mesh.frame_bounds());
  const glm::vec3 light_eye = request.light.value_or(glm::normalize(look.light));
  if (o.strokes) {
    const FigureStrokeSettings f = figure_settings(figure, o, cmd, false);
    StrokeStats stats;
    const std::vector<Stroke> strokes = find_strokes(mesh, cam, light_eye, f.settings, f.settings_of_part,
                                                     kSearchMethodNames.parse(o.search, "--search"), stats);
    const nlohmann::json j = strokes_json(mesh, cam, strokes, stats);
    if (o.json) return print_json(j);
    std::cout << mesh.name() << ": " << j["triangles"] << " triangles, " << j["edges"] << " edges\n"
              << strokes_summary(j);
    return;
  }
  LineParams params;
  params.crease_degrees = settings.crease_degrees;
  params.serial = o.serial;
  params.light = cam.eye_to_mesh(light_eye);
  const nlohmann::json j = edges_json(mesh, cam, params, o);
  if (o.json) return print_json(j);
  print_edges(mesh.name(), j, o.edges);
}

}  // namespace

void add_lines_command(CLI::App& app) {
  auto opt = std::make_shared<LinesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "lines", "Find the feature lines of one view, framed as render frames it, and print them per kind");
  add_mesh_options(*cmd, opt->mesh);
  add_view_options(*cmd, opt->view);
  add_line_settings(*cmd, *opt);
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->add_flag("--edges", opt->edges, "Also print the edges of each kind as vertex index pairs");
  cmd->add_option("--repeat", opt->repeat, "Run the per-view extraction N times and report the median time")
      ->check(CLI::Range(1, 1000000));
  cmd->add_flag("--serial", opt->serial, "Extract on one thread (the result is the same)");
  add_sequence_options(
      *cmd, opt->sequence,
      " with --strokes, each frame's strokes tracked: an \"id\" per stroke and u per point, a "
      "frame a line (with --json, one object a line)");
  cmd->add_option("--fps", opt->sequence.fps,
                  "A camera path's or an animation's sampling, frames per second (default 24)")
      ->check(CLI::Range(1, 240));
  cmd->add_flag(
      "--coherence", opt->coherence,
      "With --strokes over a sequence: print how steady the strokes are instead (pop: the share of "
      "stroke length with no stroke within 1.5 px in the next frame after the mesh's motion; drift: "
      "the median change of u there), tracked and with u reset every frame");
  cmd->add_option("--search", opt->search,
                  "How to find the lines: hierarchy (skips clusters of faces that all face one way) or brute "
                  "(tests every edge); the results are identical")
      ->check(CLI::IsMember({"hierarchy", "brute"}))
      ->capture_default_str();
  cmd->callback([opt, cmd] { run_lines(*opt, *cmd); });
}

}  // namespace airbrush::cli
