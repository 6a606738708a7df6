// portrait: the one way to render a picture. A PortraitRequest is what it is asked for with, as `airbrush
// render` (and the Python module) take it; PortraitRenderer renders a mesh and a look as a request asks, in
// a headless context of its own, keeping the mesh's GPU copy and the map while consecutive calls share them.
// The CLI, batch jobs, Python and the benchmarks render through it, so the same request gives the same
// picture everywhere.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/look/look.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/renderer.h"
#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

struct PortraitRequest {
  int width = 1024, height = 1280;
  CameraParams camera;
  std::optional<glm::vec3> light;  ///< towards the key light, eye space, unit; default: the look's
  std::string matcap;  ///< an orthographic matcap image to shade with instead of the look's source
  /// A background color, or nullopt inside for transparent; default: the look's.
  std::optional<std::optional<glm::vec3>> background;
  bool lines = true, blur = true, bare = false;
  LineMethod method = LineMethod::strokes;
  float turntable_degrees = 0.0f;  ///< the view turned about camera.up around the mesh's centre
};

/// `look` as `request` draws it: with request.matcap, that image (orthographic, its disk found) as the
/// shading source; with request.background, that background.
Look requested_look(Look look, const PortraitRequest& request);

/// The frame settings of `request` for a mesh whose bounding sphere is `sphere`: the camera framed to it
/// (turned by turntable_degrees), the request's light or else `look`'s key light, lines, blur and method.
FrameSettings portrait_frame(const PortraitRequest& request, const BoundingSphere& sphere, const Look& look);

class PortraitRenderer {
 public:
  PortraitRenderer();  ///< the context is made on first use
  ~PortraitRenderer();
  PortraitRenderer(const PortraitRenderer&) = delete;
  PortraitRenderer& operator=(const PortraitRenderer&) = delete;

  /// Readies the renderer for `mesh`, `look` and `request` (requested_look, its map, portrait_frame) and
  /// returns the frame to draw; the mesh is uploaded again only when it is another one, the map built again
  /// only when what it is made from changed (another mesh keeps it). `map`, if given, is the shading model
  /// instead of the look's. The context is current on the calling thread afterwards. Throws Error.
  FrameSettings prepare(const std::shared_ptr<const MeshTopology>& mesh, const Look& look,
                        const PortraitRequest& request, const SphereMap* map = nullptr);
  /// prepare, then the picture into `out` (linear, straight alpha; its memory reused).
  void render_into(const std::shared_ptr<const MeshTopology>& mesh, const Look& look,
                   const PortraitRequest& request, Image& out, const SphereMap* map = nullptr);
  Image render(const std::shared_ptr<const MeshTopology>& mesh, const Look& look,
               const PortraitRequest& request);
  /// prepare, then the picture as a vector drawing (render_vector.h).
  VectorDrawing render_vector(const std::shared_ptr<const MeshTopology>& mesh, const Look& look,
                              const PortraitRequest& request, const VectorOptions& options,
                              bool embed_shading);

  /// The renderer of the last prepared mesh (valid after prepare).
  Renderer& renderer() { return *renderer_; }
  const HeadlessGl& gl();
  /// How often a map was built (not reused).
  int maps_built() const { return maps_built_; }

 private:
  std::unique_ptr<HeadlessGl> gl_;  ///< declared first: outlives the renderer
  std::shared_ptr<const MeshTopology> mesh_;
  std::unique_ptr<Renderer> renderer_;
  SphereMap map_;  ///< the last map built, kept for the next mesh
  struct MapKey {
    Look inputs;                     ///< map_inputs of the look drawn
    std::optional<glm::vec3> light;  ///< the request's light
    bool operator==(const MapKey&) const = default;
  };
  std::optional<MapKey> map_key_;  ///< what map_ (the renderer's map) was made from; none: unknown
  int maps_built_ = 0;
};

}  // namespace airbrush
