#include "airbrush/render/portrait.h"

#include <chrono>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/look/look_map.h"
#include "airbrush/render/render_vector.h"

namespace airbrush {

Look requested_look(Look look, const PortraitRequest& request) {
  if (!request.matcap.empty()) {
    look.source = ShadingSource::image;
    look.image_path = request.matcap;
    look.image_circle.reset();
  }
  if (request.background) look.background = *request.background;
  return look;
}

FrameSettings portrait_frame(const PortraitRequest& request, const BoundingSphere& sphere, const Look& look) {
  FrameSettings frame;
  frame.light_eye = request.light.value_or(glm::normalize(look.light));
  frame.lines = request.lines;
  frame.blur = request.blur;
  frame.bare = request.bare;
  frame.method = request.method;
  frame.camera = frame_view(request, request.framed_to.value_or(sphere), request.turntable_degrees);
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

FrameSettings PortraitRenderer::prepare(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                        const PortraitRequest& request, GivenMap map) {
  if (context_ == PortraitContext::own_headless) gl().make_current();
  if (!renderer_ || mesh != mesh_) {
    renderer_.reset();
    mesh_.reset();
    renderer_ = std::make_unique<Renderer>(mesh);
    mesh_ = mesh;
    ++meshes_uploaded_;
    given_version_.reset();
    if (map_key_) renderer_->set_map(map_);  // the map does not depend on the mesh
  }
  const Look drawn = requested_look(look, request);
  if (map.map) {
    map_key_.reset();
    if (!(map.version && given_version_ == map.version)) {
      renderer_->set_map(*map.map);
      given_version_ = map.version;
    }
  } else {
    given_version_.reset();
    // The map depends on the shading settings and the light only (not on lines or background).
    MapKey key{map_inputs(drawn), request.light};
    if (!(map_key_ && *map_key_ == key)) {
      map_key_.reset();
      map_ = build_map(drawn, request.light);
      renderer_->set_map(map_);
      map_key_ = std::move(key);
      ++maps_built_;
    }
  }
  renderer_->set_style(drawn);
  return portrait_frame(request, renderer_->bounds(), look);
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
                                              bool embed_shading, GivenMap map) {
  const FrameSettings frame = prepare(mesh, look, request, map);
  return render_vector_drawing(*renderer_, frame, options, embed_shading);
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
  }
  timing.stats = renderer_->stats();
  return timing;
}

FrameTiming PortraitRenderer::time_vector(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                                          const PortraitRequest& request, const VectorOptions& options,
                                          bool embed_shading, int frames,
                                          const std::function<void(const VectorDrawing&)>& write) {
  const FrameSettings frame = prepare(mesh, look, request);
  FrameTiming timing;
  auto export_once = [&] {
    const VectorDrawing drawing = render_vector_drawing(*renderer_, frame, options, embed_shading);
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
  return timing;
}

}  // namespace airbrush
