// portrait: the one way to render a picture. A PortraitRequest is what it is asked for with, as `airbrush
// render` (and the Python module) take it; PortraitRenderer renders a mesh and a look as a request asks, in
// a headless context of its own or in the caller's (a window's), keeping the mesh's GPU copy and the map
// while consecutive calls share them. The CLI, batch jobs, Python, the studio and the benchmarks render
// through it, so the same request gives the same picture everywhere.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/lines/view_request.h"
#include "airbrush/look/look.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/renderer.h"
#include "airbrush/vector/vector_drawing.h"

namespace airbrush {

/// A picture to render: the view (its size, camera and light; checked(view) holds its rules) and how to
/// draw it.
struct PortraitRequest : ViewRequest {
  std::string matcap;  ///< an orthographic matcap image to shade with instead of the look's source
  /// A background color, or nullopt inside for transparent; default: the look's.
  std::optional<std::optional<glm::vec3>> background;
  /// The look's surface color instead of its own (part rules that set one keep theirs).
  std::optional<SurfaceColor> color;
  bool lines = true, blur = true, bare = false;
  bool part_ids = false;  ///< keep each pixel's part for PortraitRenderer::part_ids (picking, tests)
  bool profile = false;   ///< time each pass (FrameSettings::profile; FrameTiming::passes)
  LineMethod method = LineMethod::strokes;
  float turntable_degrees = 0.0f;  ///< the view turned about camera.up around the mesh's centre
  bool turntable = false;          ///< a frame of a turntable: every turn framed alike (frame_camera)
  /// The frame's index in a sequence drawn in order (-1: a picture alone): where the look textures its
  /// strokes or keeps vanishing ones on, frame i + 1 carries its strokes on from frame i (FrameSettings::
  /// tracker); a frame that does not follow the last one drawn starts afresh.
  int sequence_frame = -1;
  /// Frame the camera to these bounds instead of the mesh's: a simplified stand-in framed as the mesh it
  /// stands in for, so the view does not jump when one replaces the other. Borrowed: the points must outlive
  /// the call.
  std::optional<FrameBounds> framed_to;
  /// The framed view moved as a viewer moves it: the picture scaled by `zoom` about its centre, and the
  /// camera slid by `pan` framed radii along the picture's right and up (the studio's wheel and drag).
  float zoom = 1.0f;
  glm::vec2 pan{0.0f};
};

/// Where a PortraitRenderer draws: in a headless context of its own, made on first use, or in whatever
/// context is current on the calling thread (a window's); that one must be current at every call and when
/// the renderer is destroyed.
enum class PortraitContext { own_headless, caller };

/// A shading model made by the caller instead of from the look. With a version, it is uploaded only when the
/// version differs from the one uploaded last (a studio rebuilding its map as the user edits it); without
/// one, on every call.
struct GivenMap {
  const SphereMap* map = nullptr;
  std::optional<std::uint64_t> version;
  GivenMap() = default;
  GivenMap(const SphereMap* map) : map(map) {}  // NOLINT(google-explicit-constructor): uploaded every call
  GivenMap(const SphereMap& map, std::uint64_t version) : map(&map), version(version) {}
};

/// How long each of several frames took, and what the last one drew.
struct FrameTiming {
  std::vector<double> frame_ms;  ///< each timed frame, in order
  FrameStats stats;              ///< the last frame's
  /// Where the request profiles: each pass's name and its time in every timed frame, in the order run.
  std::vector<std::pair<std::string, std::vector<double>>> passes;
  PenTravel pen;  ///< a vector drawing's: the last frame's pen travel
};

/// `look` as `request` draws it: with request.matcap, that image (orthographic, its disk found) as the
/// shading source; with request.background, that background.
Look requested_look(Look look, const PortraitRequest& request);

/// The frame settings of `request` for a mesh whose bounding sphere is `sphere`: the camera framed to it,
/// or to request.framed_to (turned by turntable_degrees), the request's light or else `look`'s key light,
/// lines, blur and method.
FrameSettings portrait_frame(const PortraitRequest& request, const FrameBounds& bounds, const Look& look);

class PortraitRenderer {
 public:
  explicit PortraitRenderer(PortraitContext context = PortraitContext::own_headless);
  ~PortraitRenderer();
  PortraitRenderer(const PortraitRenderer&) = delete;
  PortraitRenderer& operator=(const PortraitRenderer&) = delete;

  /// Readies the renderer for `mesh`, `look` and `request` (requested_look, its map, portrait_frame) and
  /// returns the frame to draw; the mesh is uploaded again only when it is another one, the map built again
  /// only when what it is made from changed (another mesh keeps it). `map`, if given, is the shading model
  /// instead of the look's. The renderer's context is current on the calling thread afterwards. Throws Error.
  FrameSettings prepare(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                        const PortraitRequest& request, GivenMap map = {});
  /// prepare, then the picture into `out` (linear, straight alpha; its memory reused).
  void render_into(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                   const PortraitRequest& request, Image& out, GivenMap map = {});
  Image render(const std::shared_ptr<const MeshData>& mesh, const Look& look, const PortraitRequest& request,
               GivenMap map = {});
  /// prepare, then the picture drawn into the rectangle (x, y, request.width, request.height) of framebuffer
  /// `target` (0: the window), sRGB-encoded over the look's background or else over `background`, without
  /// the blur and with no read back (Renderer::render_to): the studio's viewport.
  void render_to(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                 const PortraitRequest& request, unsigned int target, int x, int y,
                 const glm::vec3& background, GivenMap map = {});
  /// prepare, then the picture as a vector drawing (render_vector.h).
  VectorDrawing render_vector(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                              const PortraitRequest& request, const VectorOptions& options,
                              GivenMap map = {});

  /// What the last frame drew (Renderer::stats).
  const FrameStats& stats() const;
  /// How often a mesh was uploaded (not reused from the call before).
  int meshes_uploaded() const { return meshes_uploaded_; }
  /// The mesh of the last call (null before the first).
  const std::shared_ptr<const MeshData>& mesh() const { return mesh_; }
  /// The parts of it the look shows: what was drawn.
  const std::shared_ptr<const MeshData>& shown_mesh() const { return shown_; }

  /// Renders `request` once to warm up (shaders compiled, the mesh and map uploaded), then `frames` times
  /// more, timing each; the last picture goes into `out` (`airbrush render --stats`).
  FrameTiming time_frames(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                          const PortraitRequest& request, int frames, Image& out);
  /// The same for a vector drawing: each frame rendered, turned into paths and handed to `write` (a file
  /// written), all of it timed.
  FrameTiming time_vector(const std::shared_ptr<const MeshData>& mesh, const Look& look,
                          const PortraitRequest& request, const VectorOptions& options, int frames,
                          const std::function<void(const VectorDrawing&)>& write);
  /// The renderer's own context, made if it is not yet (PortraitContext::own_headless only; else Error).
  const HeadlessGl& gl();
  /// How often a map was built (not reused).
  int maps_built() const { return maps_built_; }
  /// The look's part rules that matched no part of the last mesh drawn (indices into look.parts): worth a
  /// warning, as a look is reused across meshes.
  const std::vector<std::size_t>& unmatched_rules() const { return unmatched_rules_; }
  /// After a frame drawn with request.part_ids: each pixel's part (an index into the mesh's parts) plus one,
  /// 0 where no surface is, top row first.
  std::vector<std::uint32_t> part_ids() const;

 private:
  PortraitContext context_;
  std::unique_ptr<HeadlessGl> gl_;  ///< declared first: outlives the renderer
  std::shared_ptr<const MeshData> mesh_;
  std::unique_ptr<Renderer> renderer_;
  std::shared_ptr<const MeshData> shown_;  ///< the parts of mesh_ the look shows: what renderer_ draws
  /// What a map is made from: the look's map_inputs and the request's light.
  struct MapKey {
    Look inputs;
    std::optional<glm::vec3> light;
    bool operator==(const MapKey&) const = default;
  };
  /// The maps built lately (the map does not depend on the mesh, so another mesh keeps them), newest last.
  std::vector<std::pair<MapKey, SphereMap>> maps_;
  SphereMap given_colored_;  ///< a given map with the look's color applied (when it has one, or layers)
  /// What the renderer's map layers were made from, in order (a given map by its version); none: unknown.
  struct LayerKey {
    std::optional<MapKey> key;
    std::optional<std::uint64_t> given;
    bool operator==(const LayerKey&) const = default;
  };
  std::optional<std::vector<LayerKey>> uploaded_;
  std::vector<std::size_t> unmatched_rules_;
  std::vector<std::uint32_t> part_in_mesh_;  ///< per part of shown_, its index in mesh_
  /// The map of `key`, built now if it is not among maps_.
  const SphereMap& map_of(const MapKey& key);
  /// Gives the renderer the looks' maps and styles for its parts (part p of shown_ drawn with
  /// looks[look_of[p]]), `given` standing for looks[0]'s map.
  void set_part_looks(const std::vector<Look>& looks, const std::vector<std::uint32_t>& look_of,
                      const PortraitRequest& request, GivenMap given);
  int maps_built_ = 0, meshes_uploaded_ = 0;
  StrokeTracker tracker_;   ///< the strokes of a sequence, carried from frame to frame
  int tracked_frame_ = -2;  ///< the sequence frame drawn last
};

}  // namespace airbrush
