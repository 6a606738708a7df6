#include "airbrush/render/portrait.h"

#include <chrono>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/core/error.h"
#include "airbrush/look/look_map.h"
#include "airbrush/look/part_looks.h"
#include "airbrush/render/render_vector.h"

namespace airbrush {

Look requested_look(Look look, const PortraitRequest& request) {
  if (!request.matcap.empty()) {
    look.source = ShadingSource::image;
    look.image_path = request.matcap;
    look.image_circle.reset();
  }
  if (request.background) look.background = *request.background;
  if (request.color) look.color = *request.color;
  return look;
}

FrameSettings portrait_frame(const PortraitRequest& request, const FrameBounds& bounds, const Look& look) {
  FrameSettings frame;
  frame.light_eye = request.light.value_or(glm::normalize(look.light));
  frame.lines = request.lines;
  frame.blur = request.blur;
  frame.bare = request.bare;
  frame.part_ids = request.part_ids;
  frame.profile = request.profile;
  frame.method = request.method;
  Camera& cam = frame.camera;
  cam = frame_view(request, request.framed_to.value_or(bounds), request.turntable_degrees, request.turntable);
  if (request.pan != glm::vec2(0.0f)) {
    // The view matrix's rows are the camera's right, up and backward axes in mesh space.
    const glm::vec3 right(cam.view[0][0], cam.view[1][0], cam.view[2][0]),
        up(cam.view[0][1], cam.view[1][1], cam.view[2][1]);
    const glm::vec3 slide = cam.radius * (request.pan.x * right + request.pan.y * up);
    cam.eye += slide;
    cam.view = cam.view * glm::translate(glm::mat4(1.0f), -slide);
  }
  if (request.zoom != 1.0f)
    cam.projection =
        glm::scale(glm::mat4(1.0f), glm::vec3(request.zoom, request.zoom, 1.0f)) * cam.projection;
  return frame;
}

PortraitRenderer::PortraitRenderer(PortraitContext context) : context_(context) {}

PortraitRenderer::~PortraitRenderer() {
  if (gl_ && renderer_) gl_->make_current();
  renderer_.reset();  // in its context
}

const HeadlessGl& PortraitRenderer::gl() {
  if (context_ == PortraitContext::caller)
    throw Error("renderer", "it draws in the caller's context and has none of its own");
  if (!gl_) gl_ = HeadlessGl::create();
  return *gl_;
}

const SphereMap& PortraitRenderer::map_of(const MapKey& key) {
  for (const auto& [k, m] : maps_)
    if (k == key) return m;
  constexpr std::size_t kKept = Renderer::kMaxMaps;
  if (maps_.size() == kKept) maps_.erase(maps_.begin());
  maps_.emplace_back(key, build_map(key.inputs, key.light));
  ++maps_built_;
  return maps_.back().second;
}

void PortraitRenderer::set_part_looks(const std::vector<Look>& looks,
                                      const std::vector<std::uint32_t>& look_of,
                                      const PortraitRequest& request, GivenMap given) {
  // The looks the shown parts use, each map once (two looks that differ in their lines share a map).
  std::vector<bool> used(looks.size(), false);
  for (std::uint32_t l : look_of) used[l] = true;
  used[0] = true;  // the figure's own look: its background, blur and edge methods
  std::vector<LayerKey> layers;
  std::vector<std::uint32_t> layer_of_look(looks.size(), 0);
  for (std::size_t l = 0; l < looks.size(); ++l) {
    if (!used[l]) continue;
    LayerKey k;
    if (l == 0 && given.map)
      k.given = given.version.value_or(~std::uint64_t(0));
    else
      k.key = MapKey{map_inputs(looks[l]), request.light};
    std::size_t i = 0;
    while (i < layers.size() && !(layers[i] == k)) ++i;
    if (i == layers.size()) layers.push_back(k);
    layer_of_look[l] = static_cast<std::uint32_t>(i);
  }
  // Every map built (or found) first, then their addresses taken (building one may move the others), and
  // uploaded together only when they changed (a given map without a version: every call).
  for (const LayerKey& k : layers)
    if (k.key) map_of(*k.key);
  std::vector<const SphereMap*> maps;
  for (const LayerKey& k : layers) maps.push_back(k.key ? &map_of(*k.key) : given.map);
  const bool unversioned = given.map && !given.version;
  if (!(uploaded_ && *uploaded_ == layers) || unversioned) {
    std::vector<std::uint32_t> map_of_part(look_of.size());
    for (std::size_t p = 0; p < look_of.size(); ++p) map_of_part[p] = layer_of_look[look_of[p]];
    // Per map, whether the mesh's own colors color it (built maps keep their layers for that alone); a
    // given map of layers, or a look's color over one, is colored here as build_map colors its own.
    std::vector<SurfaceColor::Source> color_of_map(layers.size(), SurfaceColor::Source::none);
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const SurfaceColor& c = layers[i].key ? layers[i].key->inputs.color : looks[0].color;
      if (c.per_pixel()) color_of_map[i] = c.source;
    }
    for (std::size_t i = 0; i < layers.size(); ++i)
      if (!layers[i].key && !looks[0].color.per_pixel() &&
          (given.map->layers() != MapLayers::one || looks[0].color.source != SurfaceColor::Source::none)) {
        given_colored_ = colored_map(*given.map, looks[0].color);
        maps[i] = &given_colored_;
      }
    renderer_->set_maps(maps, map_of_part, color_of_map);
    uploaded_ = layers;
  }
  // The styles: one per distinct DrawStyle of the used looks.
  std::vector<DrawStyle> styles;
  std::vector<std::uint32_t> style_of_look(looks.size(), 0);
  for (std::size_t l = 0; l < looks.size(); ++l) {
    if (!used[l]) continue;
    const DrawStyle& d = looks[l];
    std::size_t i = 0;
    while (i < styles.size() && !(styles[i] == d)) ++i;
    if (i == styles.size()) styles.push_back(d);
    style_of_look[l] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> style_of_part(look_of.size());
  for (std::size_t p = 0; p < look_of.size(); ++p) style_of_part[p] = style_of_look[look_of[p]];
  renderer_->set_styles(std::move(styles), std::move(style_of_part));
}

FrameSettings PortraitRenderer::prepare(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                        const PortraitRequest& request, GivenMap map) {
  if (context_ == PortraitContext::own_headless) gl().make_current();
  const Look drawn = requested_look(look, request);
  // Which parts show, and in which looks: the look's part rules over the mesh's parts.
  const ShownFigure figure = shown_figure(mesh, drawn);
  unmatched_rules_ = figure.unmatched;
  if (!renderer_ || figure.mesh != shown_) {
    renderer_.reset();
    renderer_ = std::make_unique<Renderer>(figure.mesh);
    shown_ = figure.mesh;
    ++meshes_uploaded_;
    uploaded_.reset();
  }
  mesh_ = mesh;
  part_in_mesh_ = figure.part_in_figure;
  set_part_looks(figure.looks, figure.look_of, request, map);
  FrameSettings frame = portrait_frame(request, renderer_->mesh()->frame_bounds(), look);
  // A sequence's frames, drawn in order, carry their strokes on; any other frame starts afresh.
  if (request.sequence_frame < 0 || request.sequence_frame != tracked_frame_ + 1) tracker_.reset();
  tracked_frame_ = request.sequence_frame < 0 ? -2 : request.sequence_frame;
  if (request.sequence_frame >= 0) frame.tracker = &tracker_;
  return frame;
}

std::vector<std::uint32_t> PortraitRenderer::part_ids() const {
  if (!renderer_) return {};
  std::vector<std::uint32_t> ids = renderer_->part_ids();
  // The renderer numbers the shown parts; the caller knows the mesh's own numbers.
  for (std::uint32_t& id : ids)
    if (id > 0 && id <= part_in_mesh_.size()) id = part_in_mesh_[id - 1] + 1;
  return ids;
}

void PortraitRenderer::render_into(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                   const PortraitRequest& request, Image& out, GivenMap map) {
  const FrameSettings frame = prepare(mesh, look, request, map);
  renderer_->render_into(frame, out);
}

Image PortraitRenderer::render(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                               const PortraitRequest& request, GivenMap map) {
  Image out;
  render_into(mesh, look, request, out, map);
  return out;
}

void PortraitRenderer::render_to(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                 const PortraitRequest& request, unsigned int target, int x, int y,
                                 const glm::vec3& background, GivenMap map) {
  const FrameSettings frame = prepare(mesh, look, request, map);
  renderer_->render_to(frame, target, x, y, renderer_->style().background.value_or(background));
}

VectorDrawing PortraitRenderer::render_vector(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                              const PortraitRequest& request, const VectorOptions& options,
                                              GivenMap map) {
  const FrameSettings frame = prepare(mesh, look, request, map);
  return render_vector_drawing(*renderer_, frame, options);
}

const FrameStats& PortraitRenderer::stats() const {
  static const FrameStats none;
  return renderer_ ? renderer_->stats() : none;
}

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

FrameTiming PortraitRenderer::time_frames(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                          const PortraitRequest& request, int frames, Image& out) {
  const FrameSettings frame = prepare(mesh, look, request);
  renderer_->render_into(frame, out);  // warm-up: shader compilation, uploads
  FrameTiming timing;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    renderer_->render_into(frame, out);
    timing.frame_ms.push_back(ms_since(start));
    const auto& passes = renderer_->stats().passes;
    for (std::size_t p = 0; p < passes.size(); ++p) {
      if (p == timing.passes.size()) timing.passes.push_back({passes[p].name, {}});
      timing.passes[p].second.push_back(passes[p].ms);
    }
  }
  timing.stats = renderer_->stats();
  return timing;
}

FrameTiming PortraitRenderer::time_vector(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                          const PortraitRequest& request, const VectorOptions& options,
                                          int frames,
                                          const std::function<void(const VectorDrawing&)>& write) {
  const FrameSettings frame = prepare(mesh, look, request);
  FrameTiming timing;
  auto export_once = [&] {
    const VectorDrawing drawing = render_vector_drawing(*renderer_, frame, options);
    write(drawing);
    timing.pen = pen_travel(drawing);
  };
  export_once();  // warm-up
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    export_once();
    timing.frame_ms.push_back(ms_since(start));
  }
  timing.stats = renderer_->stats();
  // The strokes went into the drawing, not through the stroke pass: counted as that pass counts them.
  timing.stats.lines_drawn = timing.stats.segments_drawn = 0;
  for (const Stroke& s : renderer_->view_strokes())
    if (s.visible || options.hidden)
      timing.stats.lines_drawn += s.points.size(), ++timing.stats.segments_drawn;
  return timing;
}

}  // namespace airbrush
