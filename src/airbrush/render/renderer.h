// Renderer: draws a mesh as an air-brushed portrait into an offscreen framebuffer. Needs a current OpenGL
// 3.3+ core context (HeadlessGl, or a window's).
//
// A frame is: the surface (its normals, multisampled, with polygon offset so lines sit on top), resolved;
// the lit-sphere lookup once per pixel from the resolved normals; then the lines (valleys, ridges,
// silhouettes cool and warm, boundaries, non-manifold edges, in that order; depth-tested against the
// surface, so hidden lines are removed), then the image-space blur.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "airbrush/core/enum_names.h"
#include "airbrush/core/side_task.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/image/image.h"
#include "airbrush/lines/camera.h"
#include "airbrush/lines/feature_lines.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/stroke.h"
#include "airbrush/lines/stroke_tracking.h"
#include "airbrush/look/draw_style.h"
#include "airbrush/shading/key_light.h"
#include "airbrush/shading/map_color.h"
#include "airbrush/shading/sphere_map.h"

namespace airbrush {

struct RendererGl;
class LinePass;
class StrokePass;
class ScreenTiles;
class GlProgram;

enum class LineMethod {
  cpu,       ///< feature edges found on the CPU, drawn edge by edge as soft screen-space quads
  stencil,   ///< back faces drawn as wide lines over the offset surface, each pixel once (stencil)
  geometry,  ///< silhouettes and creases found on the GPU by a geometry shader over triangles with adjacency
  strokes,   ///< lines chained into tapered strokes on the CPU (smooth contours, crease hysteresis),
             ///< visibility sampled against the surface's depth, each stroke one soft strip: the default
};
inline constexpr EnumNames<LineMethod, 4> kLineMethodNames{"line method",
                                                           {"cpu", "stencil", "geometry", "strokes"}};
/// "cpu", "stencil", "geometry", "strokes"; parse throws Error naming `where`.
inline const char* line_method_name(LineMethod m) {
  return kLineMethodNames.c_name(m);
}
inline LineMethod parse_line_method(const std::string& name, const std::string& where) {
  return kLineMethodNames.parse(name, where);
}

struct FrameSettings {
  Camera camera;
  glm::vec3 light_eye = glm::normalize(kDefaultKeyLight);  ///< towards the key light, eye space, unit
  bool lines = true;
  bool blur = true;
  bool bare = false;    ///< the floor: the same geometry, depth test, one constant color, nothing else
  bool surface = true;  ///< false draws the lines alone (over the depth of the surface), for tests
  LineMethod method = LineMethod::strokes;
  /// The strokes method: find the view's strokes (Renderer::view_strokes) but draw none of them, for a
  /// vector exporter that writes them itself over the picture.
  bool strokes_as_vectors = false;
  /// The strokes method: keep the hidden parts of strokes in view_strokes (drawn only when the look draws
  /// hidden lines).
  bool keep_hidden_strokes = false;
  /// Keep each pixel's part for part_ids() (for picking and tests); figures with a map per part keep them
  /// anyway.
  bool part_ids = false;
  /// The strokes method, in the frames of a sequence drawn in order: where the look textures its strokes
  /// or keeps vanishing ones on (StrokeLook::persist_frames), their ids and parameter u are carried from
  /// the tracker's last frame (which may have been another mesh of the same topology), so that the pattern
  /// stays on the figure. Owned by the caller; null: a picture alone.
  StrokeTracker* tracker = nullptr;
  /// Time each pass (FrameStats::passes), a glFinish after each: for profiling, a little slower.
  bool profile = false;
};

struct FrameStats {
  std::size_t lines_drawn = 0;     ///< edges drawn by the CPU method (0 for the GPU methods)
  std::size_t segments_drawn = 0;  ///< the segments they were drawn as (straight runs joined)
  std::array<std::size_t, kLineKindCount> per_kind{};
  std::size_t strokes_drawn = 0;  ///< the strokes method: strokes drawn ...
  std::size_t stroke_points = 0;  ///< ... and their points
  std::array<std::size_t, kStrokeKindCount> strokes_per_kind{};
  /// Where FrameSettings::profile asked: each pass's wall time, in the order run.
  struct PassTime {
    const char* name;
    double ms;
  };
  std::vector<PassTime> passes;
};

class Renderer {
 public:
  /// Uploads the mesh (welded positions, smooth normals, triangles) and compiles the shaders. What the
  /// line methods derive from the mesh (its hierarchy, curvature) is built into `mesh` on first use.
  explicit Renderer(std::shared_ptr<const MeshData> mesh);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uses `map` for the whole surface from the next frame on.
  void set_map(const SphereMap& map);
  /// Uses `maps` (at most kMaxMaps, of any sizes and parameterizations) from the next frame on, part p's
  /// surface shaded by maps[map_of_part[p]] (one entry per part of the mesh). Maps of another size than the
  /// largest are resampled to it. `color_of_map` (one per map; absent: none) names the maps colored per
  /// pixel by the mesh's own colors (SurfaceColor::Source::vertex or texture), by the rules of
  /// colored_map; the others are drawn as they are (their first layer). Throws Error naming the mesh when it
  /// lacks the colors asked for.
  void set_maps(const std::vector<const SphereMap*>& maps, const std::vector<std::uint32_t>& map_of_part,
                const std::vector<SurfaceColor::Source>& color_of_map = {});
  static constexpr std::size_t kMaxMaps = 32;  ///< as shade_fs.glsl's kMaxMaps
  /// Draws with `style` (a look's line and stroke styles, crease threshold, blur and background) from the
  /// next frame on; the map comes by set_map.
  void set_style(const DrawStyle& style);
  /// Draws part p's strokes with styles[style_of_part[p]] (one entry per part); styles[0] is the figure's
  /// own: its background, blur and the edge-by-edge line methods'.
  void set_styles(std::vector<DrawStyle> styles, std::vector<std::uint32_t> style_of_part);

  /// Renders a frame into the internal framebuffer (resized to the camera's size) and reads it back as
  /// straight-alpha linear RGBA, top row first.
  Image render(const FrameSettings& frame);
  /// The same into `out`, reusing its pixels' memory when it is large enough (for many frames).
  void render_into(const FrameSettings& frame, Image& out);
  /// Renders into the internal framebuffer and draws the result, sRGB-encoded over `background`, into the
  /// rectangle (x, y, width, height) of framebuffer `target` (0: the window), for the studio. No read back,
  /// no blur.
  void render_to(const FrameSettings& frame, unsigned int target, int x, int y, const glm::vec3& background);

  const FrameStats& stats() const { return stats_; }
  /// The strokes of the last frame drawn with the strokes method (screen space, that frame's camera).
  const std::vector<Stroke>& view_strokes() const;
  const MeshTopology& topology() const { return mesh_->topology(); }
  const std::shared_ptr<const MeshData>& mesh() const { return mesh_; }
  const DrawStyle& style() const { return styles_.front(); }
  /// The styles and which part draws with which (set_styles).
  const std::vector<DrawStyle>& styles() const { return styles_; }
  const std::vector<std::uint32_t>& style_of_part() const { return style_of_part_; }
  /// After a frame drawn with FrameSettings::part_ids (or a map per part): each pixel's part plus one, 0
  /// where no surface is, top row first.
  std::vector<std::uint32_t> part_ids() const;
  /// The mesh's bounding sphere, as frames are framed to it.
  const BoundingSphere& bounds() const { return mesh_->bounds(); }

 private:
  void ensure_framebuffers(int width, int height);
  void draw_frame(const FrameSettings& frame);
  /// The surface pass; with `ids`, each sample's part too (and its own color, where a map takes it).
  void draw_surface(const FrameSettings& frame, bool ids);
  /// The strokes' line pass, made on first use.
  StrokePass& stroke_pass();
  /// Draws the frame's lines with its method's pass (made on the first frame that asks for it).
  void draw_lines(const FrameSettings& frame);
  /// The style's background as the framebuffers hold it (premultiplied; alpha 0 where transparent).
  glm::vec4 premultiplied_background() const;
  /// A mesh of more faces than this is dense: the shade pass's tiles come from balls about its vertices,
  /// and what needs no depth (those tiles, the strokes' chains) is found on side threads during its long
  /// surface pass. A light mesh's surface pass leaves too little idle time to be worth it: there the same
  /// work is done in turn (the idle time is the frames' encoder's, in a sequence).
  static constexpr std::size_t kDenseFaces = 200000;
  /// Starts finding the shade pass's tiles (the screen rectangles the surface may cover) on another
  /// thread (a SideTask), from the mesh and the camera alone, to run while this one issues the surface
  /// pass (whose vertex stage llvmpipe runs on this thread, leaving a core idle).
  void start_finding_shade_tiles(const FrameSettings& frame);
  /// The shade pass's tiles of `camera`'s view, marked in `tiles`, as rectangles.
  std::vector<glm::ivec4> find_shade_tiles(const Camera& camera, ScreenTiles& tiles) const;
  /// Looks up the map once per pixel from the resolved normals, into the resolved color, on the tiles
  /// start_finding_shade_tiles found.
  void shade_surface(const FrameSettings& frame, const glm::vec4& background);

  /// Whether this frame draws strokes (which read the shade pass's eye distances) or edge lines (which
  /// read a resolved depth).
  static bool draws_strokes(const FrameSettings& frame) {
    return frame.lines && frame.method == LineMethod::strokes;
  }
  static bool draws_edge_lines(const FrameSettings& frame) {
    return frame.lines && frame.method != LineMethod::strokes;
  }
  /// Whether this frame keeps each pixel's part.
  /// (and its strokes' visibility tells the parts apart: one part hides another's strokes).
  bool keeps_part_ids(const FrameSettings& frame) const {
    return frame.part_ids || per_part_maps_ || per_pixel_colors_ ||
           (topology().parts.size() > 1 && draws_strokes(frame));
  }
  void ensure_part_buffers(int width, int height);
  /// The surface color target beside the normals, at the framebuffers' size (per-pixel colors only).
  void ensure_surface_color_buffer(int width, int height);
  /// The `#define`s of the shade pass for this frame: what it uses of shade_fs.glsl's features.
  std::string shade_defines(const FrameSettings& frame) const;
  /// The shade pass's uniforms for the maps and the depth cue.
  void set_shade_uniforms(const FrameSettings& frame, const GlProgram& shade);

  std::shared_ptr<const MeshData> mesh_;
  std::vector<DrawStyle> styles_{DrawStyle{}};
  std::vector<std::uint32_t> style_of_part_;
  std::vector<int> layer_parameterizations_ =
      std::vector<int>(kMaxMaps, 0);  ///< per map layer, as shade_fs takes them
  bool per_part_maps_ = false;        ///< more than one map in use
  int map_count_ = 1;                 ///< the distinct maps in use
  std::vector<float> vertex_reach_;   ///< per vertex, its longest edge (the shade pass's tiles)
  bool closed_ = false;               ///< is_closed_and_outward: back faces culled when seen from outside
  /// Per map (as shade_fs takes them): its first layer, its layout (MapLayers), whether it is colored per
  /// pixel, its mean color (OKLab, linear).
  std::vector<int> map_base_ = std::vector<int>(kMaxMaps, 0), map_layout_ = std::vector<int>(kMaxMaps, 0),
                   map_per_pixel_ = std::vector<int>(kMaxMaps, 0);
  std::vector<glm::vec3> map_mean_lab_ = std::vector<glm::vec3>(kMaxMaps),
                         map_mean_ = std::vector<glm::vec3>(kMaxMaps);
  int map_size_ = 0;
  bool maps_have_mips_ = false;
  bool per_pixel_colors_ = false;  ///< some map is colored per pixel: the surface pass writes its colors
  std::vector<SurfaceColor::Source> surface_sources_;  ///< per part, what gl_->surface_colors was built for
  int surface_color_width_ = 0, surface_color_height_ = 0;
  int part_fb_width_ = 0, part_fb_height_ = 0;
  bool last_frame_had_ids_ = false;
  FrameStats stats_;

  std::unique_ptr<RendererGl> gl_;  ///< the OpenGL objects, all owning handles (internal/renderer_gl.h)
  int fb_width_ = 0, fb_height_ = 0, samples_ = 4;
  /// One pass per line method, each keeping its own buffers (internal/line_passes.h); made on first use.
  std::array<std::unique_ptr<LinePass>, kLineMethodNames.size()> line_passes_;
  StrokePass* stroke_pass_ = nullptr;  ///< line_passes_'s strokes pass, once made
  Image readback_;  ///< the frame as read back (premultiplied, bottom-up), kept between frames
  /// start_finding_shade_tiles' rectangles, coming. Last, so that its threads (which read the mesh and
  /// vertex_reach_) end before anything else goes.
  SideTask<std::vector<glm::ivec4>> shade_tiles_;
};

}  // namespace airbrush
