// airbrush.lines and airbrush.strokes: a view's feature edges and its strokes, found by the same pipeline as
// `airbrush lines` (the look's parts and their settings, the view framed as render frames it).
#include <cstring>

#include <pybind11/stl.h>

#include "airbrush/core/error.h"
#include "airbrush/lines/camera_path.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/lines/stroke_tracking.h"
#include "airbrush/look/look_strokes.h"
#include "airbrush/look/part_looks.h"
#include "bindings.h"
#include "keywords.h"

namespace airbrush::python {
namespace {

py::dict lines(const PyMesh& mesh, int width, int height, const py::object& look_arg,
               const py::kwargs& kwargs) {
  const Keywords k(kwargs, "lines", joined(joined(kViewKeywords, kPartKeywords), {"crease"}));
  const ViewRequest request = view_request(width, height, k);
  const Look look = look_argument(look_arg);
  LineParams params;
  params.crease_degrees = k.number("crease").value_or(look.crease_degrees);
  if (!(params.crease_degrees >= 0.0f && params.crease_degrees <= 180.0f))
    throw Error::in_field("crease", "must be from 0 to 180 degrees");
  const ShownFigure figure = shown_figure(with_parts(mesh, part_filter(k)), look);
  FeatureLines found;
  {
    py::gil_scoped_release release;
    const Camera cam = frame_view(request, figure.mesh->frame_bounds());
    params.light = cam.eye_to_mesh(request.light.value_or(glm::normalize(look.light)));
    HierarchyScratch scratch;
    figure.mesh->search().lines(cam.line_view(), params, found, scratch);
  }
  py::dict edges, counts;
  for (std::size_t kind = 0; kind < kLineKindCount; ++kind) {
    const std::string name(line_kind_name(static_cast<LineKind>(kind)));
    const auto& list = found.edges[kind];
    py::array_t<std::uint32_t> a({list.size(), std::size_t(2)});
    if (!list.empty()) std::memcpy(a.mutable_data(), list.data(), list.size() * 2 * sizeof(std::uint32_t));
    edges[name.c_str()] = a;
    counts[name.c_str()] = list.size();
  }
  py::dict out;
  out["edges"] = edges;
  out["counts"] = counts;
  return out;
}

// One frame's strokes as Python dicts: "points" (N, 4), or (N, 5) with u and an "id" where tracked.
py::list stroke_dicts(const std::vector<Stroke>& found, const MeshTopology& topology) {
  py::list out;
  for (const Stroke& s : found) {
    const bool tracked = s.id != 0 && s.u.size() == s.points.size();
    py::array_t<float> points({s.points.size(), std::size_t(tracked ? 5 : 4)});
    float* to = points.mutable_data();
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      for (int c = 0; c < 4; ++c) *to++ = s.points[i][c];
      if (tracked) *to++ = s.u[i];
    }
    py::dict d;
    if (tracked) d["id"] = s.id;
    d["kind"] = std::string(stroke_kind_name(s.kind));
    d["part"] = topology.parts[s.part].name;
    d["closed"] = s.closed;
    d["visible"] = s.visible;
    d["points"] = points;
    out.append(d);
  }
  return out;
}

// The strokes of one frame of `figure`, each part by its settings (keep_hidden, surface_points over them).
std::vector<Stroke> figure_strokes(const ShownFigure& figure, const Camera& cam, const ViewRequest& request,
                                   const Look& look, bool hidden, bool surface_points) {
  std::vector<std::uint32_t> settings_of_part;
  std::vector<StrokeSettings> settings = figure.stroke_settings(settings_of_part);
  for (StrokeSettings& s : settings)
    s.keep_hidden = s.keep_hidden || hidden, s.surface_points = surface_points;
  std::vector<Stroke> found;
  find_figure_strokes(*figure.mesh, cam, request.light.value_or(glm::normalize(look.light)), settings,
                      settings_of_part, nullptr, SearchMethod::hierarchy, found);
  return found;
}

// What makes strokes() a sequence: turntable, camera_path and fps, a mesh sequence, and frames.
struct StrokeSequence {
  int turntable = 0, fps = 24, first = 0, last = -1;
  std::optional<CameraPath> path;
  std::vector<std::shared_ptr<const MeshData>> meshes;
  std::shared_ptr<const MeshAnimation> animation;  ///< animate=True: the mesh's file's
  int length() const {
    return turntable > 0 ? turntable
           : path        ? path->frame_count(fps)
           : animation   ? animation->frame_count(fps)
                         : static_cast<int>(meshes.size());
  }
};

StrokeSequence stroke_sequence(const Keywords& k, const ViewRequest& request, const PartFilter& filter,
                               const py::object& mesh) {
  StrokeSequence q;
  q.turntable = k.value<int>("turntable", 0);
  if (k.get("turntable") && !(q.turntable >= 1 && q.turntable <= 100000))
    throw Error::in_field("turntable", "must be from 1 to 100000 frames");
  q.fps = k.value<int>("fps", 24);
  if (!(q.fps >= 1 && q.fps <= 240)) throw Error::in_field("fps", "must be from 1 to 240");
  if (const auto path = k.get("camera_path")) {
    if (q.turntable > 0) throw Error::in_field("camera_path", "one sequence at a time: not with turntable");
    const CameraParams& c = request.camera;
    if (c.eye || c.target || c.view_dir)
      throw Error::in_field("camera_path", "gives the camera (not with eye, target or view_dir)");
    if (const auto file = path_of(*path))
      q.path = load_camera_path(*file);
    else if (py::isinstance<py::dict>(*path))
      q.path = parse_camera_path(
          nlohmann::json::parse(py::module_::import("json").attr("dumps")(*path).cast<std::string>()),
          "camera_path");
    else
      k.throw_type_error("camera_path", *path, "a path or a dict of keys");
  }
  if (const auto seq = k.get("sequence")) {
    if (q.turntable > 0 || q.path)
      throw Error::in_field("sequence", "one sequence at a time: not with turntable or camera_path");
    if (!py::isinstance<py::sequence>(*seq) || py::isinstance<py::str>(*seq))
      k.throw_type_error("sequence", *seq, "a list of Meshes");
    for (const py::handle item : seq->cast<py::sequence>()) {
      if (!py::isinstance<PyMesh>(item)) k.throw_type_error("sequence", item, "a list of Meshes");
      q.meshes.push_back(with_parts(item.cast<const PyMesh&>(), filter));
    }
    if (q.meshes.empty()) throw Error::in_field("sequence", "is empty");
  }
  if (k.value<bool>("animate", false)) {
    if (q.turntable > 0 || q.path || !q.meshes.empty())
      throw Error::in_field("animate", "one sequence at a time: not with turntable, camera_path or sequence");
    if (!py::isinstance<PyMesh>(mesh))
      k.throw_type_error("mesh", mesh, "a Mesh loaded from a glTF or GLB file");
    q.animation =
        std::make_shared<const MeshAnimation>(MeshAnimation::load(mesh.cast<const PyMesh&>().data->name()));
  }
  const int n = q.length();
  q.last = n - 1;
  if (const auto frames = k.get("frames")) {
    if (n == 0) throw Error::in_field("frames", "is for a sequence: give turntable, camera_path or sequence");
    try {
      const auto pair = frames->cast<std::pair<int, int>>();
      q.first = pair.first, q.last = pair.second;
    } catch (const py::cast_error&) {
      k.throw_type_error("frames", *frames, "a pair (first, last)");
    }
    if (!(q.first >= 0 && q.first <= q.last && q.last < n))
      throw Error::in_field("frames", "must be (first, last) with 0 <= first <= last < " + std::to_string(n));
  }
  return q;
}

py::object strokes(const py::object& mesh_arg, int width, int height, const py::object& look_arg,
                   const py::kwargs& kwargs) {
  const Keywords k(kwargs, "strokes",
                   joined(joined(kViewKeywords, kPartKeywords),
                          {"hidden", "turntable", "camera_path", "fps", "sequence", "frames", "animate"}));
  const ViewRequest request = view_request(width, height, k);
  const Look look = look_argument(look_arg);
  const bool hidden = k.value<bool>("hidden", false);
  const PartFilter filter = part_filter(k);
  const StrokeSequence seq = stroke_sequence(k, request, filter, mesh_arg);
  if (mesh_arg.is_none() != !seq.meshes.empty())
    throw Error::in_field("mesh", seq.meshes.empty() ? "is needed (or give sequence=[meshes])"
                                                     : "is given by sequence: pass None");
  if (seq.meshes.empty() && !py::isinstance<PyMesh>(mesh_arg)) k.throw_type_error("mesh", mesh_arg, "a Mesh");
  const auto figure_of = [&](const std::shared_ptr<const MeshData>& m) { return shown_figure(m, look); };
  // A glTF animation's frames are the mesh's file posed, frame by frame.
  const auto posed = [&](int i) {
    return posed_mesh_data(*seq.animation, double(i) / seq.fps, filter, {},
                           mesh_arg.cast<const PyMesh&>().data->name());
  };
  const ShownFigure first =
      figure_of(seq.animation        ? posed(0)
                : seq.meshes.empty() ? with_parts(mesh_arg.cast<const PyMesh&>(), filter)
                                     : seq.meshes.front());
  if (seq.length() == 0) {
    std::vector<Stroke> found;
    {
      py::gil_scoped_release release;
      const Camera cam = frame_view(request, first.mesh->frame_bounds());
      found = figure_strokes(first, cam, request, look, hidden, false);
    }
    return stroke_dicts(found, first.mesh->topology());
  }
  // A sequence: each frame's strokes found afresh and tracked from the last.
  py::list frames;
  StrokeTracker tracker;
  const bool meshes = !seq.meshes.empty() || seq.animation;  // the mesh moves
  const FrameBounds bounds = first.mesh->frame_bounds();
  for (int i = seq.first; i <= seq.last; ++i) {
    const ShownFigure frame =
        !meshes || i == 0 ? first : figure_of(seq.animation ? posed(i) : seq.meshes[std::size_t(i)]);
    const MeshTopology& t = frame.mesh->topology();
    if (meshes && (t.vertex_count() != first.mesh->topology().vertex_count() ||
                   t.triangles != first.mesh->topology().triangles))
      throw Error::in_field("sequence[" + std::to_string(i) + "]", "has another topology than sequence[0]");
    std::vector<Stroke> found;
    {
      py::gil_scoped_release release;
      const Camera cam =
          sequence_view(request, bounds, i, seq.turntable, seq.path ? &*seq.path : nullptr, seq.fps);
      found = figure_strokes(frame, cam, request, look, hidden, meshes);
      tracker.track(found, cam, meshes ? &t.positions : nullptr);
    }
    py::dict d;
    d["frame"] = i;
    d["strokes"] = stroke_dicts(found, t);
    frames.append(d);
  }
  return frames;
}

}  // namespace

void register_lines(py::module_& m) {
  const ViewRequest defaults;
  m.def(
      "lines", &lines, py::arg("mesh"), py::arg("width") = defaults.width,
      py::arg("height") = defaults.height, py::arg("look") = py::none(),
      R"(The feature edges of the view render frames for the same keywords, as `airbrush lines --json --edges`:
{"edges": {kind: (N, 2) uint32 vertex indices}, "counts": {kind: N}}. Keywords: the view's (view_dir, eye,
target, up, ortho, fov, margin, framing, light), parts and hide, crease (degrees; default: the look's).)");
  m.def("strokes", &strokes, py::arg("mesh").none(true), py::arg("width") = defaults.width,
        py::arg("height") = defaults.height, py::arg("look") = py::none(),
        R"(The visible strokes of the view, as the look draws them (its parts and their settings), framed as
render frames it: a list of {"kind", "part", "closed", "visible", "points": (N, 4) float32 (x, y, depth,
warm)}. Keywords: the view's, parts and hide, hidden (also the hidden parts, "visible": False).
A sequence (turntable=N; camera_path=PATH or a dict {"keys": [...]}, sampled at fps=24; or
sequence=[Mesh, ...] of one topology with mesh=None; animate=True, the glTF mesh's first animation at
fps; frames=(first, last) of it) gives a list of
{"frame": i, "strokes": [...]}, each stroke tracked from frame to frame: an "id" kept while it persists and
points (N, 5) with u, the brush parameter in pixels along it, fifth.)");
}

}  // namespace airbrush::python
